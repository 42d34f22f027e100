// SPDX-License-Identifier: MIT
// librsr from C#: a P/Invoke binding of include/rsr.h for Mono, .NET and
// the C# engines (Unity, Godot). The C handles live in SafeHandles, so a
// map or path is freed exactly once, by Dispose or by the finalizer; every
// failed call throws RsrException with the status and rsr_last_error().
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
        InProgress = 1, // not an error: more work is left (rsr_map_maintain)
        InvalidArgument = -1,
        OutOfMemory = -2,
        OutOfBounds = -3,
        Blocked = -4,
        NoPath = -5,
        Parse = -6,
        IO = -7,
        NotPreprocessed = -8,
        Internal = -9,
    }

    public enum Neighborhood { Four = 4, Eight = 8 }
    public enum Algorithm { Auto = 0, AStar = 1, Rsr = 2, Jps = 3, JpsPlus = 4, JpsPruned = 5, Wavefront = 6, JpsLandmarks = 7 }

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
        [DllImport(Lib)] internal static extern int rsr_map_is_blocked(MapHandle map, int x, int y);
        [DllImport(Lib)] internal static extern Status rsr_preprocess(MapHandle map);
        [DllImport(Lib)] internal static extern Status rsr_map_maintain(MapHandle map, ulong maxNs);
        [DllImport(Lib)] internal static extern int rsr_map_is_preprocessed(MapHandle map);
        [DllImport(Lib)] internal static extern Status rsr_map_get_stat(MapHandle map, int key, out ulong value);
        [DllImport(Lib)] internal static extern Status rsr_update_cell(MapHandle map, int x, int y, int blocked);

        [DllImport(Lib)] internal static extern Status rsr_path_create(out PathHandle path);
        [DllImport(Lib)] internal static extern void rsr_path_destroy(IntPtr path);
        [DllImport(Lib)] internal static extern Status rsr_find_path_with(MapHandle map, int sx, int sy, int gx, int gy, Algorithm algorithm, PathHandle path);
        [DllImport(Lib)] internal static extern UIntPtr rsr_path_size(PathHandle path);
        [DllImport(Lib)] internal static extern IntPtr rsr_path_points(PathHandle path);
        [DllImport(Lib)] internal static extern double rsr_path_cost(PathHandle path);
        [DllImport(Lib)] internal static extern ulong rsr_path_nodes_expanded(PathHandle path);
        [DllImport(Lib)] internal static extern Status rsr_find_paths(MapHandle map, Query[] queries, UIntPtr n, IntPtr paths,
                                                                     [Out] double[] costs, [Out] Status[] statuses, uint threads);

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
        public bool IsPreprocessed { get { return Native.rsr_map_is_preprocessed(Handle) != 0; } }

        /// <summary>map[x, y]: true when blocked; setting it is rsr_update_cell.</summary>
        public bool this[int x, int y]
        {
            get { return Native.rsr_map_is_blocked(Handle, x, y) != 0; }
            set { Native.Check(Native.rsr_update_cell(Handle, x, y, value ? 1 : 0)); }
        }

        public void Preprocess() { Native.Check(Native.rsr_preprocess(Handle)); }

        /// <summary>rsr_map_maintain: brings back what updates left short of a fresh
        /// preprocess (the landmarks computed again, the block tree built again, the
        /// default search chosen again), each step only while what is left of maxNs ns
        /// covers it; true when nothing is left.</summary>
        public bool Maintain(ulong maxNs = ulong.MaxValue)
        {
            Status st = Native.rsr_map_maintain(Handle, maxNs);
            if (st == Status.InProgress) return false;
            Native.Check(st);
            return true;
        }

        /// <summary>rsr_map_get_stat with the RSR_MAP_STAT_* number.</summary>
        public ulong Stat(int key)
        {
            ulong value;
            Native.Check(Native.rsr_map_get_stat(Handle, key, out value));
            return value;
        }

        /// <summary>Finds an optimal path into <paramref name="path"/> (reused, no allocation once warm).</summary>
        public void FindPath(int sx, int sy, int gx, int gy, Path path, Algorithm algorithm = Algorithm.Auto)
        {
            if (path == null) throw new ArgumentNullException("path");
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
        /// A batch over <paramref name="threads"/> C threads (0: one per core):
        /// fills costs[i] and statuses[i] for each query; a failed query has
        /// its own status, not an exception.
        /// </summary>
        public void FindPaths(Query[] queries, double[] costs, Status[] statuses, uint threads = 0)
        {
            if (queries == null || costs == null || statuses == null) throw new ArgumentNullException();
            if (costs.Length < queries.Length || statuses.Length < queries.Length)
                throw new ArgumentException("costs and statuses need one element per query");
            Native.Check(Native.rsr_find_paths(Handle, queries, new UIntPtr((ulong)queries.Length), IntPtr.Zero,
                                               costs, statuses, threads));
        }

        public bool IsDisposed { get { return Handle.IsClosed; } }
        public void Dispose() { Handle.Dispose(); }
    }
}
