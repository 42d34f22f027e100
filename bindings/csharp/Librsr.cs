// SPDX-License-Identifier: MIT
// librsr from C#: a P/Invoke binding of include/rsr.h for Mono, .NET and
// the C# engines (Unity, Godot). Every function of the header has its
// declaration in Native and a method or property over it. The C handles
// live in SafeHandles, so a map or path is freed exactly once, by Dispose
// or by the finalizer; every failed call throws RsrException with the
// status and rsr_last_error().
using System;
using System.Runtime.InteropServices;
using System.Text;
using Microsoft.Win32.SafeHandles;

namespace Librsr
{
    /// <summary>rsr_status: 0 ok, negative errors whose numbers never change.</summary>
    public enum Status
    {
        Ok = 0,
        InProgress = 1, // not an error: more work is left (rsr_map_maintain, sliced searches)
        InvalidArgument = -1,
        OutOfMemory = -2,
        OutOfBounds = -3,
        Blocked = -4,
        NoPath = -5,
        Parse = -6,
        IO = -7,
        NotPreprocessed = -8,
        Internal = -9,
        MapChanged = -10, // the map changed under a time-sliced search, now cancelled
        Budget = -11, // the search spent its Request.MaxExpansions without an answer
    }

    public enum Neighborhood { Four = 4, Eight = 8 }
    public enum Algorithm { Auto = 0, AStar = 1, Rsr = 2, Jps = 3, JpsPlus = 4, JpsPruned = 5, Wavefront = 6, JpsLandmarks = 7 }

    /// <summary>rsr_option: per-map switches, each on (true) by default.</summary>
    public enum Option
    {
        PerimeterReduction = 1,
        OnlinePruning = 2,
        MergeRectangles = 3,
        RunEnds = 4,
        ParallelPreprocess = 5,
        Rectangles = 6,
        Landmarks = 7,
    }

    /// <summary>rsr_map_stat: what Map.Stat reads.</summary>
    public enum MapStat
    {
        FreeCells = 1,
        Rectangles = 2,
        Retained = 3,
        MemoryBytes = 4,
        PreprocessNs = 5,
        RectangleSlots = 6,
        DefaultAlgorithm = 7,
        Components = 8,
        BlockTree = 9,
        Landmarks = 10,
    }

    /// <summary>rsr_point: a cell, x the column and y the row.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct Point
    {
        public int X, Y;
        public Point(int x, int y) { X = x; Y = y; }
        public override string ToString() { return "(" + X + ", " + Y + ")"; }
    }

    /// <summary>rsr_query: one query of a batch.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct Query
    {
        public int Sx, Sy, Gx, Gy;
        public Query(int sx, int sy, int gx, int gy) { Sx = sx; Sy = sy; Gx = gx; Gy = gy; }
    }

    /// <summary>rsr_request_flag: bits of Request.Flags.</summary>
    [Flags]
    public enum RequestFlags : uint
    {
        None = 0,
        /// <summary>An unreachable goal (blocked or cut off) is answered with the path to the
        /// reachable cell nearest to it; Path.Partial then says so.</summary>
        Nearest = 1,
    }

    /// <summary>
    /// rsr_request: one query for Map.FindPath, Map.BeginFindPath and
    /// Map.FindPaths, any combination of algorithm, agent size, nearest goal and
    /// expansion budget. The struct grows in later releases: Size says how much of it
    /// the caller knows, and the constructor sets it to Marshal.SizeOf(Request); a
    /// Request with another Size (default(Request) has 0) is refused with
    /// Status.InvalidArgument.
    /// </summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct Request
    {
        public uint Size;
        public RequestFlags Flags;
        public int Sx, Sy, Gx, Gy;
        public Algorithm Algorithm;
        /// <summary>The agent's side (1..Rsr.MaxAgentSize, above 1 enabled first); 0 means 1.</summary>
        public int AgentSize;
        /// <summary>The most expansions the search may make (0: no limit); past it Status.Budget.</summary>
        public ulong MaxExpansions;

        /// <summary>The struct's size as this binding knows it, what Size must hold.</summary>
        public static readonly uint CurrentSize = (uint)Marshal.SizeOf(typeof(Request));

        public Request(int sx, int sy, int gx, int gy, Algorithm algorithm = Algorithm.Auto, int agentSize = 1,
                       bool nearest = false, ulong maxExpansions = 0)
        {
            Size = CurrentSize;
            Flags = nearest ? RequestFlags.Nearest : RequestFlags.None;
            Sx = sx; Sy = sy; Gx = gx; Gy = gy;
            Algorithm = algorithm;
            AgentSize = agentSize;
            MaxExpansions = maxExpansions;
        }

        /// <summary>RequestFlags.Nearest as a switch.</summary>
        public bool Nearest
        {
            get { return (Flags & RequestFlags.Nearest) != 0; }
            set { Flags = value ? Flags | RequestFlags.Nearest : Flags & ~RequestFlags.Nearest; }
        }
    }

    /// <summary>A rectangle of the decomposition: top-left cell and size.</summary>
    public struct Rectangle
    {
        public int X, Y, Width, Height;
        public Rectangle(int x, int y, int width, int height) { X = x; Y = y; Width = width; Height = height; }
        public override string ToString() { return "(" + X + ", " + Y + ") " + Width + "x" + Height; }
    }

    /// <summary>A failed librsr call: its status and the library's message.</summary>
    public class RsrException : Exception
    {
        public Status Status { get; private set; }
        public RsrException(Status status, string message) : base(message) { Status = status; }
    }

    /// <summary>An rsr_map *, destroyed with rsr_map_destroy.</summary>
    public sealed class MapHandle : SafeHandleZeroOrMinusOneIsInvalid
    {
        public MapHandle() : base(true) { }
        protected override bool ReleaseHandle() { Native.rsr_map_destroy(handle); return true; }
    }

    /// <summary>An rsr_path *, destroyed with rsr_path_destroy.</summary>
    public sealed class PathHandle : SafeHandleZeroOrMinusOneIsInvalid
    {
        public PathHandle() : base(true) { }
        protected override bool ReleaseHandle() { Native.rsr_path_destroy(handle); return true; }
    }

    /// <summary>The C functions, one to one. "rsr" is librsr.so.1 (Librsr.dll.config maps it for Mono).</summary>
    internal static class Native
    {
        const string Lib = "rsr";

        // Strings come back as IntPtr: they are the library's static or
        // thread-local storage, which the marshaller must not free.
        [DllImport(Lib)] internal static extern IntPtr rsr_status_string(Status status);
        [DllImport(Lib)] internal static extern IntPtr rsr_last_error();
        [DllImport(Lib)] internal static extern IntPtr rsr_version();
        [DllImport(Lib)] internal static extern uint rsr_version_number();

        [DllImport(Lib)] internal static extern Status rsr_map_create(int width, int height, byte[] blocked, Neighborhood nb, out MapHandle map);
        [DllImport(Lib)] internal static extern Status rsr_map_load(byte[] path, Neighborhood nb, out MapHandle map);
        [DllImport(Lib)] internal static extern Status rsr_map_parse(byte[] text, UIntPtr length, Neighborhood nb, out MapHandle map);
        [DllImport(Lib)] internal static extern Status rsr_map_copy(MapHandle map, out MapHandle copy);
        [DllImport(Lib)] internal static extern void rsr_map_destroy(IntPtr map);
        [DllImport(Lib)] internal static extern int rsr_map_width(MapHandle map);
        [DllImport(Lib)] internal static extern int rsr_map_height(MapHandle map);
        [DllImport(Lib)] internal static extern Neighborhood rsr_map_neighborhood(MapHandle map);
        [DllImport(Lib)] internal static extern int rsr_map_is_blocked(MapHandle map, int x, int y);

        [DllImport(Lib)] internal static extern Status rsr_preprocess(MapHandle map);
        [DllImport(Lib)] internal static extern int rsr_map_is_preprocessed(MapHandle map);
        [DllImport(Lib)] internal static extern Status rsr_map_set_option(MapHandle map, Option key, int value);
        [DllImport(Lib)] internal static extern Status rsr_map_get_option(MapHandle map, Option key, out int value);
        [DllImport(Lib)] internal static extern Status rsr_map_get_stat(MapHandle map, int key, out ulong value);
        [DllImport(Lib)] internal static extern int rsr_map_rectangle_at(MapHandle map, int x, int y);
        [DllImport(Lib)] internal static extern Status rsr_map_rectangle(MapHandle map, int id, out int x, out int y, out int width, out int height);
        [DllImport(Lib)] internal static extern int rsr_map_is_retained(MapHandle map, int x, int y);

        [DllImport(Lib)] internal static extern Status rsr_update_cell(MapHandle map, int x, int y, int blocked);
        [DllImport(Lib)] internal static extern Status rsr_update_region(MapHandle map, int x, int y, int width, int height, byte[] blocked);
        [DllImport(Lib)] internal static extern Status rsr_map_maintain(MapHandle map, ulong maxNs);

        [DllImport(Lib)] internal static extern Status rsr_path_create(out PathHandle path);
        [DllImport(Lib)] internal static extern void rsr_path_destroy(IntPtr path);
        [DllImport(Lib)] internal static extern Status rsr_find_path(MapHandle map, int sx, int sy, int gx, int gy, PathHandle path);
        [DllImport(Lib)] internal static extern Status rsr_find_path_with(MapHandle map, int sx, int sy, int gx, int gy, Algorithm algorithm, PathHandle path);
        [DllImport(Lib)] internal static extern UIntPtr rsr_path_size(PathHandle path);
        [DllImport(Lib)] internal static extern IntPtr rsr_path_points(PathHandle path);
        [DllImport(Lib)] internal static extern double rsr_path_cost(PathHandle path);
        [DllImport(Lib)] internal static extern ulong rsr_path_nodes_expanded(PathHandle path);
        [DllImport(Lib)] internal static extern ulong rsr_path_nodes_generated(PathHandle path);
        [DllImport(Lib)] internal static extern UIntPtr rsr_path_memory_bytes(PathHandle path);
        // paths: null, or one rsr_path * per query (IntPtr.Zero where not wanted).
        [DllImport(Lib)] internal static extern Status rsr_find_paths(MapHandle map, Query[] queries, UIntPtr n, IntPtr[] paths,
                                                                     [Out] double[] costs, [Out] Status[] statuses, uint threads);
        [DllImport(Lib)] internal static extern Status rsr_find_paths_sized(MapHandle map, Query[] queries, UIntPtr n, int agentSize,
                                                                           IntPtr[] paths, [Out] double[] costs,
                                                                           [Out] Status[] statuses, uint threads);
        [DllImport(Lib)] internal static extern Status rsr_find_path_nearest(MapHandle map, int sx, int sy, int gx, int gy, Algorithm algorithm,
                                                                            PathHandle path, out int partial);

        [DllImport(Lib)] internal static extern Status rsr_map_enable_agent_size(MapHandle map, int size);
        [DllImport(Lib)] internal static extern Status rsr_map_disable_agent_size(MapHandle map, int size);
        [DllImport(Lib)] internal static extern int rsr_map_agent_size_enabled(MapHandle map, int size);
        [DllImport(Lib)] internal static extern int rsr_map_agent_fits(MapHandle map, int x, int y, int size);
        [DllImport(Lib)] internal static extern Status rsr_find_path_sized(MapHandle map, int sx, int sy, int gx, int gy, int agentSize, PathHandle path);

        [DllImport(Lib)] internal static extern uint rsr_map_component(MapHandle map, int x, int y);
        [DllImport(Lib)] internal static extern int rsr_map_connected(MapHandle map, int ax, int ay, int bx, int by);

        // points: null with capacity 0 to ask for the count.
        [DllImport(Lib)] internal static extern UIntPtr rsr_path_waypoints(PathHandle path, [Out] Point[] points, UIntPtr capacity);
        [DllImport(Lib)] internal static extern UIntPtr rsr_path_smoothed(MapHandle map, PathHandle path, [Out] Point[] points, UIntPtr capacity,
                                                                         out double length);

        [DllImport(Lib)] internal static extern Status rsr_find_path_begin(MapHandle map, int sx, int sy, int gx, int gy, Algorithm algorithm, PathHandle path);
        [DllImport(Lib)] internal static extern Status rsr_find_path_begin_sized(MapHandle map, int sx, int sy, int gx, int gy, int agentSize,
                                                                                Algorithm algorithm, PathHandle path);
        [DllImport(Lib)] internal static extern Status rsr_find_path_step(MapHandle map, PathHandle path, ulong maxExpansions);
        [DllImport(Lib)] internal static extern Status rsr_find_path_step_timed(MapHandle map, PathHandle path, ulong maxExpansions, ulong maxNs);
        [DllImport(Lib)] internal static extern void rsr_find_path_cancel(PathHandle path);

        // The general query (0.3): one rsr_request for one-shot, sliced and batch calls.
        [DllImport(Lib)] internal static extern Status rsr_find_path_request(MapHandle map, [In] ref Request request, PathHandle path);
        [DllImport(Lib)] internal static extern Status rsr_find_path_begin_request(MapHandle map, [In] ref Request request, PathHandle path);
        // requests: an array whose stride is each request's Size, Marshal.SizeOf(Request).
        [DllImport(Lib)] internal static extern Status rsr_find_paths_request(MapHandle map, [In] Request[] requests, UIntPtr n, IntPtr[] paths,
                                                                             [Out] double[] costs, [Out] Status[] statuses, uint threads);
        [DllImport(Lib)] internal static extern int rsr_path_partial(PathHandle path);

        internal static string Utf8(IntPtr s)
        {
            if (s == IntPtr.Zero) return "";
            int n = 0;
            while (Marshal.ReadByte(s, n) != 0) n++;
            var bytes = new byte[n];
            Marshal.Copy(s, bytes, 0, n);
            return Encoding.UTF8.GetString(bytes);
        }

        internal static void Check(Status status)
        {
            if (status == Status.Ok) return;
            string detail = Utf8(rsr_last_error());
            if (detail.Length == 0) detail = Utf8(rsr_status_string(status));
            throw new RsrException(status, detail);
        }

        /// <summary>Check for a call that may also answer RSR_IN_PROGRESS: true when done.</summary>
        internal static bool Done(Status status)
        {
            if (status == Status.InProgress) return false;
            Check(status);
            return true;
        }

        internal static byte[] CString(string s)
        {
            if (s.IndexOf('\0') >= 0) throw new ArgumentException("string contains a NUL character");
            return Encoding.UTF8.GetBytes(s + "\0");
        }
    }

    public static class Rsr
    {
        public static string Version { get { return Native.Utf8(Native.rsr_version()); } }
        public static uint VersionNumber { get { return Native.rsr_version_number(); } }
        public static string StatusString(Status status) { return Native.Utf8(Native.rsr_status_string(status)); }

        /// <summary>RSR_MAX_AGENT_SIZE: the largest agent side.</summary>
        public const int MaxAgentSize = 8;
    }

    /// <summary>
    /// An optimal path and the scratch of the search that found it (rsr_path).
    /// Reuse one per thread across queries; Dispose frees it.
    /// </summary>
    public sealed class Path : IDisposable
    {
        internal readonly PathHandle Handle;

        public Path() { Native.Check(Native.rsr_path_create(out Handle)); }

        public int Count { get { return checked((int)Native.rsr_path_size(Handle).ToUInt64()); } }
        public double Cost { get { return Native.rsr_path_cost(Handle); } }
        public ulong NodesExpanded { get { return Native.rsr_path_nodes_expanded(Handle); } }
        public ulong NodesGenerated { get { return Native.rsr_path_nodes_generated(Handle); } }

        /// <summary>
        /// True when the last query on the path was a nearest one (RequestFlags.Nearest,
        /// FindPathNearest) whose goal could not be reached: the path ends at the
        /// reachable cell nearest to the goal instead.
        /// </summary>
        public bool Partial { get { return Native.rsr_path_partial(Handle) != 0; } }

        /// <summary>Bytes the path holds: its result and the search scratch it keeps for reuse.</summary>
        public ulong MemoryBytes { get { return Native.rsr_path_memory_bytes(Handle).ToUInt64(); } }

        /// <summary>The cells, start and goal included, copied out of the path.</summary>
        public Point[] Points
        {
            get
            {
                int n = Count;
                var points = new Point[n];
                IntPtr raw = Native.rsr_path_points(Handle);
                int size = Marshal.SizeOf(typeof(Point));
                for (int i = 0; i < n; i++)
                    points[i] = (Point)Marshal.PtrToStructure(new IntPtr(raw.ToInt64() + (long)i * size), typeof(Point));
                return points;
            }
        }

        /// <summary>The first and last cells and every cell where the direction changes.</summary>
        public Point[] Waypoints
        {
            get
            {
                ulong n = Native.rsr_path_waypoints(Handle, null, UIntPtr.Zero).ToUInt64();
                var points = new Point[checked((int)n)];
                if (n > 0) Native.rsr_path_waypoints(Handle, points, new UIntPtr(n));
                return points;
            }
        }

        /// <summary>
        /// The path shortened by string pulling over its waypoints (cell centres in
        /// line of sight on <paramref name="map"/>, the map it was found on); not an
        /// optimal any-angle path. <paramref name="length"/> is its Euclidean length.
        /// </summary>
        public Point[] Smoothed(Map map, out double length)
        {
            if (map == null) throw new ArgumentNullException("map");
            ulong n = Native.rsr_path_smoothed(map.Handle, Handle, null, UIntPtr.Zero, out length).ToUInt64();
            var points = new Point[checked((int)n)];
            if (n > 0) Native.rsr_path_smoothed(map.Handle, Handle, points, new UIntPtr(n), out length);
            return points;
        }

        public Point[] Smoothed(Map map)
        {
            double length;
            return Smoothed(map, out length);
        }

        /// <summary>Drops the time-sliced search under way on this path, if any; the path is left empty.</summary>
        public void Cancel() { Native.rsr_find_path_cancel(Handle); }

        public void Dispose() { Handle.Dispose(); }
    }

    /// <summary>A grid map (rsr_map). Dispose frees it; queries may run on several threads at once, updates alone.</summary>
    public sealed class Map : IDisposable
    {
        internal readonly MapHandle Handle;

        Map(MapHandle handle) { Handle = handle; }

        /// <summary>width x height cells; blocked row-major, nonzero = blocked, or null for all free.</summary>
        public Map(int width, int height, byte[] blocked = null, Neighborhood nb = Neighborhood.Eight)
        {
            if (blocked != null && (long)blocked.Length != (long)width * height)
                throw new ArgumentException("blocked has " + blocked.Length + " cells, expected " + width + " x " + height);
            Native.Check(Native.rsr_map_create(width, height, blocked, nb, out Handle));
        }

        /// <summary>Loads a Moving AI .map file.</summary>
        public static Map Load(string path, Neighborhood nb = Neighborhood.Eight)
        {
            MapHandle h;
            Native.Check(Native.rsr_map_load(Native.CString(path), nb, out h));
            return new Map(h);
        }

        /// <summary>Parses Moving AI map text.</summary>
        public static Map Parse(string text, Neighborhood nb = Neighborhood.Eight)
        {
            byte[] bytes = Encoding.UTF8.GetBytes(text);
            MapHandle h;
            Native.Check(Native.rsr_map_parse(bytes, new UIntPtr((ulong)bytes.Length), nb, out h));
            return new Map(h);
        }

        public Map Copy()
        {
            MapHandle h;
            Native.Check(Native.rsr_map_copy(Handle, out h));
            return new Map(h);
        }

        public int Width { get { return Native.rsr_map_width(Handle); } }
        public int Height { get { return Native.rsr_map_height(Handle); } }
        public Neighborhood Neighborhood { get { return Native.rsr_map_neighborhood(Handle); } }
        public bool IsPreprocessed { get { return Native.rsr_map_is_preprocessed(Handle) != 0; } }

        /// <summary>map[x, y]: true when blocked; setting it is rsr_update_cell.</summary>
        public bool this[int x, int y]
        {
            get { return Native.rsr_map_is_blocked(Handle, x, y) != 0; }
            set { Native.Check(Native.rsr_update_cell(Handle, x, y, value ? 1 : 0)); }
        }

        /// <summary>
        /// rsr_update_region: sets a width x height block at (x, y) at once from
        /// blocked (row-major, nonzero = blocked); the block lies inside the map.
        /// </summary>
        public void UpdateRegion(int x, int y, int width, int height, byte[] blocked)
        {
            if (blocked == null) throw new ArgumentNullException("blocked");
            if (width < 0 || height < 0 || (long)blocked.Length != (long)width * height)
                throw new ArgumentException("blocked has " + blocked.Length + " cells, expected " + width + " x " + height);
            Native.Check(Native.rsr_update_region(Handle, x, y, width, height, blocked));
        }

        public void Preprocess() { Native.Check(Native.rsr_preprocess(Handle)); }

        /// <summary>rsr_map_set_option: takes effect at once, rebuilding what depends on it.</summary>
        public void SetOption(Option key, bool value) { Native.Check(Native.rsr_map_set_option(Handle, key, value ? 1 : 0)); }

        public bool GetOption(Option key)
        {
            int value;
            Native.Check(Native.rsr_map_get_option(Handle, key, out value));
            return value != 0;
        }

        /// <summary>rsr_map_maintain: brings back what updates left short of a fresh
        /// preprocess (the landmarks computed again, the block tree built again, the
        /// default search chosen again), each step only while what is left of maxNs ns
        /// covers it; true when nothing is left.</summary>
        public bool Maintain(ulong maxNs = ulong.MaxValue) { return Native.Done(Native.rsr_map_maintain(Handle, maxNs)); }

        /// <summary>rsr_map_get_stat with the RSR_MAP_STAT_* number.</summary>
        public ulong Stat(int key)
        {
            ulong value;
            Native.Check(Native.rsr_map_get_stat(Handle, key, out value));
            return value;
        }

        public ulong Stat(MapStat key) { return Stat((int)key); }

        /// <summary>What Algorithm.Auto runs on this map now.</summary>
        public Algorithm DefaultAlgorithm { get { return (Algorithm)Stat(MapStat.DefaultAlgorithm); } }

        // -- the decomposition ------------------------------------------------

        /// <summary>Id of the rectangle holding (x, y), or -1 (blocked, outside, no rectangles).</summary>
        public int RectangleAt(int x, int y) { return Native.rsr_map_rectangle_at(Handle, x, y); }

        /// <summary>Rectangle <paramref name="id"/>; OutOfBounds for an id that names none.</summary>
        public Rectangle Rectangle(int id)
        {
            Rectangle r;
            Native.Check(Native.rsr_map_rectangle(Handle, id, out r.X, out r.Y, out r.Width, out r.Height));
            return r;
        }

        /// <summary>True when (x, y) is a retained node of the reduced graph.</summary>
        public bool IsRetained(int x, int y) { return Native.rsr_map_is_retained(Handle, x, y) != 0; }

        // -- connected components ----------------------------------------------

        /// <summary>Component id of (x, y): equal for two free cells exactly when a path joins them; 0 blocked or outside.</summary>
        public uint Component(int x, int y) { return Native.rsr_map_component(Handle, x, y); }

        /// <summary>True when both cells are free and joined by a path; O(1).</summary>
        public bool Connected(int ax, int ay, int bx, int by) { return Native.rsr_map_connected(Handle, ax, ay, bx, by) != 0; }

        // -- agents of several sizes ---------------------------------------------
        // A size-k agent is a k x k square named by its top-left cell, its anchor.

        /// <summary>Builds the view for agents of side size (1..Rsr.MaxAgentSize; 1 is the map itself).</summary>
        public void EnableAgentSize(int size) { Native.Check(Native.rsr_map_enable_agent_size(Handle, size)); }

        /// <summary>Frees the view of size (not 1); a size not enabled is a no-op.</summary>
        public void DisableAgentSize(int size) { Native.Check(Native.rsr_map_disable_agent_size(Handle, size)); }

        public bool AgentSizeEnabled(int size) { return Native.rsr_map_agent_size_enabled(Handle, size) != 0; }

        /// <summary>True when a size x size agent anchored at (x, y) lies inside the map on free cells.</summary>
        public bool AgentFits(int x, int y, int size) { return Native.rsr_map_agent_fits(Handle, x, y, size) != 0; }

        /// <summary>Finds an optimal path into <paramref name="path"/> (reused, no allocation once warm).</summary>
        public void FindPath(int sx, int sy, int gx, int gy, Path path, Algorithm algorithm = Algorithm.Auto)
        {
            if (path == null) throw new ArgumentNullException("path");
            if (algorithm == Algorithm.Auto)
                Native.Check(Native.rsr_find_path(Handle, sx, sy, gx, gy, path.Handle));
            else
                Native.Check(Native.rsr_find_path_with(Handle, sx, sy, gx, gy, algorithm, path.Handle));
        }

        /// <summary>A new Path holding the optimal path (the caller disposes it).</summary>
        public Path FindPath(int sx, int sy, int gx, int gy, Algorithm algorithm = Algorithm.Auto)
        {
            var path = new Path();
            try { FindPath(sx, sy, gx, gy, path, algorithm); }
            catch { path.Dispose(); throw; }
            return path;
        }

        /// <summary>
        /// Answers <paramref name="request"/> into <paramref name="path"/>: an optimal path
        /// by its algorithm for its agent size, to the nearest reachable cell when
        /// RequestFlags.Nearest is set and the goal cannot be reached (Path.Partial),
        /// within its expansion budget (else Status.Budget). Throws RsrException with
        /// Status.InvalidArgument for a Size this library does not know.
        /// </summary>
        public void FindPath(Request request, Path path)
        {
            if (path == null) throw new ArgumentNullException("path");
            Native.Check(Native.rsr_find_path_request(Handle, ref request, path.Handle));
        }

        /// <summary>A new Path answering <paramref name="request"/> (the caller disposes it).</summary>
        public Path FindPath(Request request)
        {
            var path = new Path();
            try { FindPath(request, path); }
            catch { path.Dispose(); throw; }
            return path;
        }

        /// <summary>
        /// For an agent of side <paramref name="agentSize"/> (enabled first with
        /// EnableAgentSize): an optimal path from anchor to anchor into
        /// <paramref name="path"/>, its points anchors, with the size's default search.
        /// </summary>
        public void FindPathSized(int sx, int sy, int gx, int gy, int agentSize, Path path)
        {
            if (path == null) throw new ArgumentNullException("path");
            Native.Check(Native.rsr_find_path_sized(Handle, sx, sy, gx, gy, agentSize, path.Handle));
        }

        /// <summary>
        /// An optimal path towards (gx, gy), a goal that may be blocked or cut off
        /// (it must be on the map): FindPath's when the goal is reachable (returns
        /// false), else the path to the reachable cell nearest to it (straight-line
        /// distance; ties by cost, then row, then column) and returns true (partial).
        /// Never throws NoPath.
        /// </summary>
        public bool FindPathNearest(int sx, int sy, int gx, int gy, Path path, Algorithm algorithm = Algorithm.Auto)
        {
            if (path == null) throw new ArgumentNullException("path");
            int partial;
            Native.Check(Native.rsr_find_path_nearest(Handle, sx, sy, gx, gy, algorithm, path.Handle, out partial));
            return partial != 0;
        }

        // -- time-sliced queries -------------------------------------------------
        // The search lives in the Path: BeginFindPath starts it, StepFindPath
        // advances it until it returns true (the path is then filled), Path.Cancel
        // drops it. The answer is FindPath's. If the map changes between steps
        // the next step throws RsrException with Status.MapChanged.

        /// <summary>Starts a time-sliced search; true when it needed no step (the path is filled).</summary>
        public bool BeginFindPath(int sx, int sy, int gx, int gy, Path path, Algorithm algorithm = Algorithm.Auto)
        {
            if (path == null) throw new ArgumentNullException("path");
            return Native.Done(Native.rsr_find_path_begin(Handle, sx, sy, gx, gy, algorithm, path.Handle));
        }

        /// <summary>As BeginFindPath for an agent of side agentSize, anchor to anchor (FindPathSized's answer).</summary>
        public bool BeginFindPathSized(int sx, int sy, int gx, int gy, int agentSize, Path path, Algorithm algorithm = Algorithm.Auto)
        {
            if (path == null) throw new ArgumentNullException("path");
            return Native.Done(Native.rsr_find_path_begin_sized(Handle, sx, sy, gx, gy, agentSize, algorithm, path.Handle));
        }

        /// <summary>
        /// Starts a time-sliced answer to <paramref name="request"/> (FindPath(request)'s
        /// answer); true when it needed no step. The steps together count against the
        /// request's MaxExpansions: the step past it throws with Status.Budget.
        /// </summary>
        public bool BeginFindPath(Request request, Path path)
        {
            if (path == null) throw new ArgumentNullException("path");
            return Native.Done(Native.rsr_find_path_begin_request(Handle, ref request, path.Handle));
        }

        /// <summary>At most maxExpansions expansions of the search on path; true when done.</summary>
        public bool StepFindPath(Path path, ulong maxExpansions)
        {
            if (path == null) throw new ArgumentNullException("path");
            return Native.Done(Native.rsr_find_path_step(Handle, path.Handle, maxExpansions));
        }

        /// <summary>
        /// As StepFindPath, stopping also after about maxNs nanoseconds (the clock is
        /// read every 32 expansions; ulong.MaxValue is no limit); true when done.
        /// </summary>
        public bool StepFindPath(Path path, ulong maxExpansions, ulong maxNs)
        {
            if (path == null) throw new ArgumentNullException("path");
            return Native.Done(Native.rsr_find_path_step_timed(Handle, path.Handle, maxExpansions, maxNs));
        }

        // -- batches ---------------------------------------------------------------

        /// <summary>
        /// A batch over <paramref name="threads"/> C threads (0: one per core):
        /// fills costs[i] and statuses[i] for each query; a failed query has
        /// its own status, not an exception.
        /// </summary>
        public void FindPaths(Query[] queries, double[] costs, Status[] statuses, uint threads = 0)
        {
            FindPaths(queries, null, costs, statuses, threads, 1);
        }

        /// <summary>As FindPaths for agents of side agentSize (anchors, as FindPathSized).</summary>
        public void FindPaths(Query[] queries, double[] costs, Status[] statuses, uint threads, int agentSize)
        {
            FindPaths(queries, null, costs, statuses, threads, agentSize);
        }

        /// <summary>
        /// As FindPaths, also filling paths[i] (distinct Paths, or null where the
        /// points are not wanted; paths itself may be null) with query i's result.
        /// </summary>
        public void FindPaths(Query[] queries, Path[] paths, double[] costs, Status[] statuses, uint threads = 0,
                              int agentSize = 1)
        {
            if (queries == null || costs == null || statuses == null) throw new ArgumentNullException();
            if (costs.Length < queries.Length || statuses.Length < queries.Length
                || (paths != null && paths.Length < queries.Length))
                throw new ArgumentException("costs, statuses and paths need one element per query");
            var n = new UIntPtr((ulong)queries.Length);
            if (paths == null)
            {
                Native.Check(agentSize == 1
                    ? Native.rsr_find_paths(Handle, queries, n, null, costs, statuses, threads)
                    : Native.rsr_find_paths_sized(Handle, queries, n, agentSize, null, costs, statuses, threads));
                return;
            }
            // The raw handles stay valid during the call: each is AddRef'd first.
            var distinct = new System.Collections.Generic.HashSet<Path>();
            foreach (Path p in paths)
                if (p != null && !distinct.Add(p)) throw new ArgumentException("paths must be distinct objects");
            var raw = new IntPtr[queries.Length];
            var held = new bool[queries.Length];
            try
            {
                for (int i = 0; i < queries.Length; i++)
                {
                    if (paths[i] == null) continue;
                    paths[i].Handle.DangerousAddRef(ref held[i]);
                    raw[i] = paths[i].Handle.DangerousGetHandle();
                }
                Native.Check(agentSize == 1
                    ? Native.rsr_find_paths(Handle, queries, n, raw, costs, statuses, threads)
                    : Native.rsr_find_paths_sized(Handle, queries, n, agentSize, raw, costs, statuses, threads));
            }
            finally
            {
                for (int i = 0; i < queries.Length; i++)
                    if (held[i]) paths[i].Handle.DangerousRelease();
            }
        }

        /// <summary>
        /// A batch of requests, each answered as FindPath(request) (its own algorithm,
        /// agent size, flags and budget): costs[i] and statuses[i] for each.
        /// </summary>
        public void FindPaths(Request[] requests, double[] costs, Status[] statuses, uint threads = 0)
        {
            FindPaths(requests, null, costs, statuses, threads);
        }

        /// <summary>
        /// As FindPaths(requests, costs, statuses, threads), also filling paths[i]
        /// (distinct Paths, or null where not wanted; paths itself may be null). Every
        /// request must have the same Size (InvalidArgument for the batch otherwise).
        /// </summary>
        public void FindPaths(Request[] requests, Path[] paths, double[] costs, Status[] statuses, uint threads = 0)
        {
            if (requests == null || costs == null || statuses == null) throw new ArgumentNullException();
            if (costs.Length < requests.Length || statuses.Length < requests.Length
                || (paths != null && paths.Length < requests.Length))
                throw new ArgumentException("costs, statuses and paths need one element per request");
            var n = new UIntPtr((ulong)requests.Length);
            WithRawPaths(paths, requests.Length,
                         raw => Native.rsr_find_paths_request(Handle, requests, n, raw, costs, statuses, threads));
        }

        /// <summary>
        /// Runs batch with paths as raw rsr_path handles (null when paths is null), each
        /// handle AddRef'd for the call, and checks its status.
        /// </summary>
        void WithRawPaths(Path[] paths, int count, Func<IntPtr[], Status> batch)
        {
            if (paths == null)
            {
                Native.Check(batch(null));
                return;
            }
            var distinct = new System.Collections.Generic.HashSet<Path>();
            for (int i = 0; i < count; i++)
                if (paths[i] != null && !distinct.Add(paths[i])) throw new ArgumentException("paths must be distinct objects");
            var raw = new IntPtr[count];
            var held = new bool[count];
            try
            {
                for (int i = 0; i < count; i++)
                {
                    if (paths[i] == null) continue;
                    paths[i].Handle.DangerousAddRef(ref held[i]);
                    raw[i] = paths[i].Handle.DangerousGetHandle();
                }
                Native.Check(batch(raw));
            }
            finally
            {
                for (int i = 0; i < count; i++)
                    if (held[i]) paths[i].Handle.DangerousRelease();
            }
        }

        public bool IsDisposed { get { return Handle.IsClosed; } }
        public void Dispose() { Handle.Dispose(); }
    }
}
