// SPDX-License-Identifier: MIT
// The C# binding against the real librsr (meson test csharp): known
// answers for every call of the binding (paths, batches, options, the
// decomposition, components, agents, nearest goals, waypoints, smoothing,
// time-sliced searches, maintenance, requests), exceptions with the library's
// message, and handles freed once. Exits non-zero on the first failed check.
using System;
using Librsr;

static class TestLibrsr
{
    static int checks;

    static void Check(bool ok, string what)
    {
        checks++;
        if (!ok) throw new Exception("check failed: " + what);
    }

    static RsrException Throws(Action action)
    {
        try { action(); }
        catch (RsrException e) { return e; }
        throw new Exception("no RsrException thrown");
    }

    static bool Near(double a, double b) { return Math.Abs(a - b) < 1e-9; }

    static bool SamePoints(Point[] a, Point[] b)
    {
        if (a.Length != b.Length) return false;
        for (int i = 0; i < a.Length; i++)
            if (a[i].X != b[i].X || a[i].Y != b[i].Y) return false;
        return true;
    }

    static string Show(Point[] pts) { return string.Join(" ", Array.ConvertAll(pts, p => p.ToString())); }

    static readonly double Sqrt2 = Math.Sqrt(2.0);

    // Options, statistics, the rectangles and the retained nodes of a map
    // with a wall: the decomposition covers exactly the free cells.
    static void Decomposition()
    {
        const string text = "type octile\nheight 3\nwidth 5\nmap\n.....\n.@@@.\n.....\n";
        using (var m = Map.Parse(text))
        using (var four = Map.Parse(text, Neighborhood.Four))
        {
            Check(m.Neighborhood == Neighborhood.Eight && four.Neighborhood == Neighborhood.Four, "neighborhood");
            Check(m.RectangleAt(0, 0) == -1 && m.Stat(MapStat.Rectangles) == 0, "no rectangles before preprocess");
            Check(m.DefaultAlgorithm == Algorithm.Jps, "default before preprocess: " + m.DefaultAlgorithm);
            foreach (Option o in Enum.GetValues(typeof(Option)))
                Check(m.GetOption(o), "option " + o + " on by default");
            m.Preprocess();
            Check(m.Stat(MapStat.FreeCells) == 12, "free cells");
            ulong slots = m.Stat(MapStat.RectangleSlots);
            ulong area = 0, rects = 0;
            for (int id = 0; id < (int)slots; id++)
            {
                Rectangle r;
                try { r = m.Rectangle(id); }
                catch (RsrException e) { Check(e.Status == Status.OutOfBounds, "unused id"); continue; }
                rects++;
                area += (ulong)(r.Width * r.Height);
                for (int y = r.Y; y < r.Y + r.Height; y++)
                    for (int x = r.X; x < r.X + r.Width; x++)
                        Check(!m[x, y] && m.RectangleAt(x, y) == id, "rectangle " + id + " " + r + " holds (" + x + ", " + y + ")");
            }
            Check(rects == m.Stat(MapStat.Rectangles) && area == 12, "rectangles cover the free cells: " + rects + ", " + area);
            Check(m.RectangleAt(2, 1) == -1, "a blocked cell is in no rectangle");
            Check(Throws(() => m.Rectangle(-1)).Status == Status.OutOfBounds, "rectangle -1");
            int retained = 0;
            for (int y = 0; y < 3; y++)
                for (int x = 0; x < 5; x++)
                    if (m.IsRetained(x, y)) retained++;
            // The wall leaves the columns 0 and 4 as the only ways between the rows.
            Check(retained == 6 && (ulong)retained == m.Stat(MapStat.Retained), "retained nodes: " + retained);
            Check(m.IsRetained(0, 0) && m.IsRetained(4, 2) && !m.IsRetained(2, 0), "which are retained");

            m.SetOption(Option.RunEnds, false);
            Check(!m.GetOption(Option.RunEnds) && m.IsPreprocessed, "run ends off");
            using (var p = new Path())
            {
                Check(Throws(() => m.FindPath(0, 0, 4, 2, p, Algorithm.JpsPlus)).Status == Status.NotPreprocessed,
                      "JPS+ without run ends");
                m.SetOption(Option.RunEnds, true);
                m.FindPath(0, 0, 4, 2, p, Algorithm.JpsPlus);
                Check(Near(p.Cost, 6), "JPS+ again, around the wall: " + p.Cost);
            }
            Check(Throws(() => m.SetOption((Option)99, true)).Status == Status.InvalidArgument, "unknown option");
            Check(Throws(() => m.GetOption((Option)99)).Status == Status.InvalidArgument, "unknown option read");
            Check(Throws(() => m.Stat((MapStat)99)).Status == Status.InvalidArgument, "unknown statistic");
        }
    }

    // A cell walled off in a corner: components, the nearest reachable
    // goal, and a region update that joins the two.
    static void ComponentsAndNearest()
    {
        const string text = "type octile\nheight 3\nwidth 5\nmap\n.....\n..@@@\n..@..\n";
        using (var m = Map.Parse(text))
        using (var p = new Path())
        {
            m.Preprocess();
            Check(m.Stat(MapStat.Components) == 2, "two components");
            Check(m.Component(0, 0) != 0 && m.Component(0, 0) == m.Component(1, 2), "one component");
            Check(m.Component(4, 2) != 0 && m.Component(4, 2) != m.Component(0, 0), "the corner is its own");
            Check(m.Component(2, 1) == 0 && m.Component(9, 9) == 0, "blocked and outside: 0");
            Check(m.Connected(0, 0, 1, 2) && !m.Connected(0, 0, 4, 2) && !m.Connected(0, 0, 2, 1), "connected");

            Check(Throws(() => m.FindPath(0, 0, 4, 2, p)).Status == Status.NoPath, "no path to the corner");
            // (4, 0) is the reachable cell nearest to (4, 2): distance 2.
            Check(m.FindPathNearest(0, 0, 4, 2, p), "partial");
            Point[] pts = p.Points;
            Check(pts.Length == 5 && pts[4].X == 4 && pts[4].Y == 0 && Near(p.Cost, 4), "nearest: " + Show(pts));
            Check(m.FindPathNearest(0, 0, 3, 1, p, Algorithm.AStar) && p.Points[p.Count - 1].X == 3
                  && p.Points[p.Count - 1].Y == 0, "a blocked goal: " + Show(p.Points));
            Check(!m.FindPathNearest(0, 0, 1, 2, p), "reachable: not partial");
            Point[] nearest = p.Points;
            m.FindPath(0, 0, 1, 2, p);
            Check(SamePoints(nearest, p.Points), "reachable: FindPath's path");
            Check(Throws(() => m.FindPathNearest(2, 1, 0, 0, p)).Status == Status.Blocked, "blocked start");
            Check(Throws(() => m.FindPathNearest(0, 0, 5, 0, p)).Status == Status.OutOfBounds, "goal outside");

            m.UpdateRegion(2, 1, 3, 1, new byte[] { 0, 0, 0 });
            Check(!m[3, 1] && m.Connected(0, 0, 4, 2) && m.Stat(MapStat.Components) == 1, "region freed");
            m.FindPath(0, 0, 4, 2, p);
            Check(Near(p.Cost, 2 + 2 * Sqrt2), "through the opening: " + p.Cost);
            Check(Throws(() => m.UpdateRegion(4, 2, 2, 1, new byte[] { 1, 1 })).Status == Status.OutOfBounds,
                  "region outside");
            Check(!m[4, 2], "a failed region changes nothing");
            Check(m.Maintain(), "maintain: nothing left");
        }
    }

    // A 2x2 agent on a 7x4 map: the wall's two cells in the lower rows make
    // it pass through the top row (cost 5 + 2 sqrt 2; a cell agent: 3 + 2 sqrt 2).
    static void Agents()
    {
        const string text = "type octile\nheight 4\nwidth 7\nmap\n.......\n.......\n...@...\n...@...\n";
        using (var m = Map.Parse(text))
        using (var p = new Path())
        {
            m.Preprocess();
            Check(m.AgentSizeEnabled(1) && !m.AgentSizeEnabled(2), "sizes enabled at first");
            Check(Throws(() => m.FindPathSized(0, 2, 5, 2, 2, p)).Status == Status.InvalidArgument, "size 2 not enabled");
            m.EnableAgentSize(2);
            Check(m.AgentSizeEnabled(2), "size 2 enabled");
            Check(m.AgentFits(2, 0, 2) && !m.AgentFits(2, 1, 2) && !m.AgentFits(6, 0, 2) && m.AgentFits(6, 0, 1),
                  "agent fits");
            m.FindPathSized(0, 2, 5, 2, 2, p);
            Check(Near(p.Cost, 5 + 2 * Sqrt2) && p.Points[0].X == 0 && p.Points[p.Count - 1].X == 5, "size 2: " + p.Cost);
            Point[] sized = p.Points;
            foreach (Point a in sized) Check(m.AgentFits(a.X, a.Y, 2), "anchor " + a + " fits");
            m.FindPathSized(0, 2, 5, 2, 1, p);
            Check(Near(p.Cost, 3 + 2 * Sqrt2), "size 1: " + p.Cost);
            Check(Throws(() => m.FindPathSized(2, 2, 5, 2, 2, p)).Status == Status.Blocked, "anchor on the wall");

            // Sliced for size 2: the same path as the one-shot query.
            using (var s = new Path())
            {
                bool done = m.BeginFindPathSized(0, 2, 5, 2, 2, s);
                int steps = 0;
                while (!done) { done = m.StepFindPath(s, 1); steps++; }
                Check(steps > 0 && SamePoints(s.Points, sized), "sliced size 2: " + Show(s.Points));
            }

            var queries = new[] { new Query(0, 2, 5, 2), new Query(5, 2, 0, 2), new Query(3, 3, 0, 0) };
            var costs = new double[3];
            var statuses = new Status[3];
            m.FindPaths(queries, costs, statuses, 2, 2);
            Check(statuses[0] == Status.Ok && Near(costs[0], 5 + 2 * Sqrt2) && Near(costs[1], costs[0]), "sized batch");
            Check(statuses[2] == Status.Blocked, "sized batch failure: " + statuses[2]);
            var paths = new[] { new Path(), null, new Path() };
            try
            {
                m.FindPaths(queries, paths, costs, statuses, 1, 2);
                Check(SamePoints(paths[0].Points, sized) && paths[2].Count == 0, "sized batch paths");
                Check(Throws(() => m.FindPaths(queries, costs, statuses, 1, 3)).Status == Status.InvalidArgument,
                      "batch of a size not enabled");
            }
            finally { foreach (Path q in paths) if (q != null) q.Dispose(); }

            m.DisableAgentSize(2);
            Check(!m.AgentSizeEnabled(2), "size 2 disabled");
            Check(Throws(() => m.DisableAgentSize(1)).Status == Status.InvalidArgument, "size 1 stays");
            Check(Throws(() => m.EnableAgentSize(Rsr.MaxAgentSize + 1)).Status == Status.InvalidArgument, "size too large");
        }
    }

    // Waypoints and the string-pulled path on an open map: the grid path
    // (0, 0) -> (4, 2) costs 2 + 2 sqrt 2, its smoothing is the straight line.
    static void Smoothing()
    {
        using (var m = new Map(5, 5))
        using (var p = m.FindPath(0, 0, 4, 2))
        {
            Check(Near(p.Cost, 2 + 2 * Sqrt2), "open map cost");
            Point[] w = p.Waypoints;
            Check(w.Length == 3 && w[0].X == 0 && w[0].Y == 0 && w[2].X == 4 && w[2].Y == 2, "waypoints " + Show(w));
            double length;
            Point[] s = p.Smoothed(m, out length);
            Check(s.Length == 2 && s[1].X == 4 && s[1].Y == 2 && Near(length, Math.Sqrt(20)), "smoothed " + Show(s) + " " + length);
            Check(p.Smoothed(m).Length == 2, "smoothed without length");
            Check(p.NodesGenerated >= p.NodesExpanded && p.MemoryBytes > 0, "counters and memory");
        }
        using (var m = Map.Parse("type octile\nheight 3\nwidth 5\nmap\n.....\n.@@@.\n.....\n"))
        using (var p = m.FindPath(0, 1, 4, 1))
        {
            // Around the wall: nothing to cut, the waypoints are the smoothed path.
            Point[] w = p.Waypoints;
            double length;
            Check(w.Length == 4 && SamePoints(p.Smoothed(m, out length), w) && Near(length, 6), "around the wall " + Show(w));
        }
        using (var empty = new Path())
        using (var m = new Map(2, 2))
        {
            double length;
            Check(empty.Waypoints.Length == 0 && empty.Smoothed(m, out length).Length == 0 && length == 0, "empty path");
            ulong before = empty.MemoryBytes;
            m.FindPath(0, 0, 1, 1, empty, Algorithm.AStar);
            Check(empty.MemoryBytes >= before && empty.MemoryBytes > 0, "memory grows with a search: " + before
                  + " -> " + empty.MemoryBytes);
        }
    }

    // Time-sliced searches on arena2 give the one-shot answer; a change of
    // the map cancels one; Cancel drops one.
    static void Slicing(Map m)
    {
        foreach (Algorithm a in new[] { Algorithm.Auto, Algorithm.AStar, Algorithm.Rsr, Algorithm.Jps, Algorithm.JpsPlus })
        {
            using (var one = new Path())
            using (var s = new Path())
            {
                m.FindPath(91, 2, 279, 207, one, a);
                Check(!m.BeginFindPath(91, 2, 279, 207, s, a) && s.Count == 0, a + ": begun, not done");
                int steps = 0;
                while (!m.StepFindPath(s, 10)) steps++;
                Check(steps > 0 && SamePoints(s.Points, one.Points) && Near(s.Cost, one.Cost), a + ": sliced = one-shot");

                Check(!m.BeginFindPath(91, 2, 279, 207, s, a), a + ": begun again");
                steps = 0;
                while (!m.StepFindPath(s, ulong.MaxValue, 0)) steps++;
                Check(SamePoints(s.Points, one.Points), a + ": timed steps = one-shot");
            }
        }
        using (var s = new Path())
        {
            Check(m.BeginFindPath(91, 2, 91, 2, s) && s.Count == 1 && s.Cost == 0, "begun at the goal: done");
            Check(!m.BeginFindPath(91, 2, 279, 207, s, Algorithm.AStar), "begun");
            Check(!m.StepFindPath(s, 1) && s.NodesExpanded == 1, "one expansion");
            s.Cancel();
            Check(s.Count == 0, "cancelled path is empty");
            Check(Throws(() => m.StepFindPath(s, 1)).Status == Status.InvalidArgument, "no search after cancel");

            Check(!m.BeginFindPath(91, 2, 279, 207, s, Algorithm.AStar), "begun again");
            Check(!m.StepFindPath(s, 1), "stepped");
            bool was = m[150, 100];
            m[150, 100] = !was;
            RsrException e = Throws(() => m.StepFindPath(s, 1));
            Check(e.Status == Status.MapChanged, "map changed: " + e.Status);
            m[150, 100] = was;
            Check(Throws(() => m.BeginFindPath(-1, 0, 5, 5, s)).Status == Status.OutOfBounds, "begin outside");
            Check(m.Maintain(), "maintain after updates");
            Check(m.Maintain(0), "nothing left to maintain");
        }
    }

    static Status StatusOf(Action action)
    {
        try { action(); }
        catch (RsrException e) { return e.Status; }
        return Status.Ok;
    }

    // The general query on the agents' map: a 2x2 agent towards anchor (3, 2),
    // which covers the wall; of the anchors at distance 1 only (4, 2) fits,
    // reached through the top rows at 6 + sqrt 2. Budgets, slices and batches
    // of requests give the one-shot answers.
    static void Requests(Map arena)
    {
        Check(Request.CurrentSize == 40 && new Request(0, 0, 1, 1).Size == 40, "Request size " + Request.CurrentSize);
        Check(Rsr.StatusString(Status.Budget) == "search budget spent", "budget status string");
        const string text = "type octile\nheight 4\nwidth 7\nmap\n.......\n.......\n...@...\n...@...\n";
        using (var m = Map.Parse(text))
        using (var p = new Path())
        using (var s = new Path())
        {
            m.EnableAgentSize(2);
            Check(Throws(() => m.FindPathSized(0, 2, 3, 2, 2, p)).Status == Status.Blocked, "sized goal on the wall");
            var r = new Request(0, 2, 3, 2, agentSize: 2, nearest: true);
            Check(r.Nearest && r.Flags == RequestFlags.Nearest && r.AgentSize == 2, "request fields");
            m.FindPath(r, p);
            Point[] pts = p.Points;
            Check(p.Partial && pts[0].X == 0 && pts[0].Y == 2 && pts[pts.Length - 1].X == 4 && pts[pts.Length - 1].Y == 2,
                  "nearest for size 2: " + Show(pts));
            Check(Near(p.Cost, 6 + Sqrt2), "nearest for size 2 cost " + p.Cost);
            foreach (Point a in pts) Check(m.AgentFits(a.X, a.Y, 2), "anchor " + a + " fits");
            foreach (Algorithm a in new[] { Algorithm.AStar, Algorithm.Jps, Algorithm.Wavefront })
                using (var q = m.FindPath(new Request(0, 2, 3, 2, a, 2, true)))
                    Check(q.Partial && Near(q.Cost, p.Cost), a + " for size 2: " + q.Cost);
            m.FindPath(new Request(0, 2, 5, 2, agentSize: 2, nearest: true), s);
            Check(!s.Partial && Near(s.Cost, 5 + 2 * Sqrt2), "a reachable goal is not partial");
            Check(m.FindPathNearest(0, 0, 3, 3, s) && s.Partial, "FindPathNearest sets Partial too");
            m.FindPath(0, 0, 6, 0, s);
            Check(!s.Partial, "a later query clears Partial");

            // Sliced: the one-shot answer, partial included.
            bool done = m.BeginFindPath(r, s);
            while (!done) done = m.StepFindPath(s, 1);
            Check(s.Partial && SamePoints(s.Points, pts) && s.Cost == p.Cost, "sliced request: " + Show(s.Points));

            // A budget below what the search took fails; at it, the same path.
            var astar = new Request(0, 2, 3, 2, Algorithm.AStar, 2, true);
            m.FindPath(astar, p);
            ulong took = p.NodesExpanded;
            Point[] full = p.Points;
            Check(took > 1, "A* expansions " + took);
            astar.MaxExpansions = took - 1;
            Check(Throws(() => m.FindPath(astar, s)).Status == Status.Budget && s.Count == 0 && !s.Partial,
                  "budget too small");
            Check(Throws(() => { bool d = m.BeginFindPath(astar, s); while (!d) d = m.StepFindPath(s, 1); })
                  .Status == Status.Budget, "sliced budget too small");
            astar.MaxExpansions = took;
            m.FindPath(astar, s);
            Check(SamePoints(s.Points, full) && s.Partial && s.NodesExpanded == took, "budget enough: " + Show(s.Points));

            // A batch of mixed requests: each the one-shot answer.
            var requests = new[] {
                r, astar, new Request(0, 2, 3, 2, Algorithm.AStar, 2, true, took - 1),
                new Request(0, 0, 6, 3), new Request(0, 0, 6, 3, Algorithm.Jps, 1, false, 1000),
                new Request(3, 2, 0, 0), new Request(0, 0, 5, 2, Algorithm.JpsPlus, 2),
                new Request(0, 2, 3, 3, agentSize: 2, nearest: true),
            };
            int count = requests.Length;
            var costs = new double[count];
            var statuses = new Status[count];
            var paths = new Path[count];
            for (int i = 0; i < count; i++) paths[i] = new Path();
            try
            {
                foreach (uint threads in new uint[] { 0, 1, 2 })
                {
                    m.FindPaths(requests, paths, costs, statuses, threads);
                    for (int i = 0; i < count; i++)
                    {
                        Status one = StatusOf(() => m.FindPath(requests[i], s));
                        Check(statuses[i] == one, "batch request " + i + ": " + statuses[i] + ", one-shot " + one);
                        Check(SamePoints(paths[i].Points, s.Points) && paths[i].Partial == s.Partial
                              && costs[i] == (one == Status.Ok ? s.Cost : 0.0), "batch request " + i + " path");
                    }
                    Check(statuses[0] == Status.Ok && statuses[2] == Status.Budget && statuses[5] == Status.Blocked
                          && paths[0].Partial && !paths[3].Partial, "batch statuses");
                }
                var only = new double[count];
                m.FindPaths(requests, only, statuses);
                Check(only[0] == costs[0] && only[7] == costs[7], "batch without paths");

                // The size field: what this library knows, the same throughout a batch.
                var bad = r;
                bad.Size = 8;
                Check(Throws(() => m.FindPath(bad, s)).Status == Status.InvalidArgument, "size 8 refused");
                Check(Throws(() => m.BeginFindPath(bad, s)).Status == Status.InvalidArgument, "size 8 refused (sliced)");
                Check(Throws(() => m.FindPath(default(Request), s)).Status == Status.InvalidArgument, "default(Request) refused");
                requests[3].Size += 8;
                Check(Throws(() => m.FindPaths(requests, costs, statuses)).Status == Status.InvalidArgument,
                      "a batch of mixed sizes refused");
                var unknown = new Request(0, 0, 1, 1);
                unknown.Flags = (RequestFlags)2;
                Check(Throws(() => m.FindPath(unknown, s)).Status == Status.InvalidArgument, "an unknown flag refused");
                var twice = new[] { paths[0], paths[0] };
                try { m.FindPaths(new[] { r, r }, twice, costs, statuses); Check(false, "one path twice"); }
                catch (ArgumentException) { }
            }
            finally { foreach (Path q in paths) q.Dispose(); }
        }

        // On arena2: a budget across slices, and a request equal to FindPath.
        using (var one = arena.FindPath(91, 2, 279, 207, Algorithm.JpsPlus))
        using (var s = new Path())
        {
            var r = new Request(91, 2, 279, 207, Algorithm.JpsPlus);
            arena.FindPath(r, s);
            Check(SamePoints(s.Points, one.Points) && s.NodesExpanded == one.NodesExpanded, "request = FindPath");
            r.MaxExpansions = one.NodesExpanded - 1;
            Check(!arena.BeginFindPath(r, s), "budgeted search begun");
            RsrException e = Throws(() => { while (!arena.StepFindPath(s, 5)) { } });
            Check(e.Status == Status.Budget && e.Message.Length > 0, "budget across steps: " + e.Status);
            r.MaxExpansions = one.NodesExpanded;
            Check(!arena.BeginFindPath(r, s), "begun again");
            while (!arena.StepFindPath(s, 5)) { }
            Check(SamePoints(s.Points, one.Points) && Near(s.Cost, one.Cost), "enough budget across steps");
        }
    }

    static int Main(string[] args)
    {
        string maps = args.Length > 0 ? args[0] : "data/maps";
        try
        {
            Check(Rsr.Version.Split('.').Length == 3, "version " + Rsr.Version);

            const string text = "type octile\nheight 3\nwidth 5\nmap\n.....\n.@@@.\n.....\n";
            using (var m = Map.Parse(text))
            using (var path = new Path())
            {
                m.Preprocess();
                Check(m.Width == 5 && m.Height == 3 && m.IsPreprocessed, "parsed map");
                m.FindPath(0, 1, 4, 1, path);
                Check(path.Count == 7 && path.Cost == 6.0, "around the wall: " + path.Count + " cells, cost " + path.Cost);
                Point[] pts = path.Points;
                Check(pts[0].X == 0 && pts[0].Y == 1 && pts[6].X == 4 && pts[6].Y == 1, "ends " + pts[0] + " " + pts[6]);

                RsrException e = Throws(() => m.FindPath(1, 1, 4, 1, path));
                Check(e.Status == Status.Blocked && e.Message.Length > 0, "blocked start: " + e.Status + " " + e.Message);
                e = Throws(() => m.FindPath(0, 0, 9, 0, path));
                Check(e.Status == Status.OutOfBounds, "outside: " + e.Status);
                Check(path.Count == 0, "a failed query leaves the path empty");

                m[2, 0] = true;
                m[2, 2] = true;
                e = Throws(() => m.FindPath(0, 0, 4, 0, path));
                Check(e.Status == Status.NoPath, "walled off: " + e.Status);
            }

            RsrException pe = Throws(() => Map.Parse("type octile\nheight 2\nwidth 3\nmap\n...\n..\n"));
            Check(pe.Status == Status.Parse && pe.Message.Contains("line"), "parse error: " + pe.Message);
            RsrException ie = Throws(() => Map.Load(System.IO.Path.Combine(maps, "no-such.map")));
            Check(ie.Status == Status.IO, "missing file: " + ie.Status);
            RsrException ae = Throws(() => new Map(0, 4));
            Check(ae.Status == Status.InvalidArgument, "zero width: " + ae.Status);

            using (var m = Map.Load(System.IO.Path.Combine(maps, "arena2.map")))
            {
                m.Preprocess();
                double cost;
                using (var p = m.FindPath(91, 2, 279, 207))
                {
                    cost = p.Cost;
                    Check(p.Count > 1 && Math.Abs(p.Cost - 326.8477631085024) < 1e-9, "arena2 cost " + p.Cost);
                }
                using (var astar = m.FindPath(91, 2, 279, 207, Algorithm.AStar))
                    Check(Math.Abs(astar.Cost - cost) < 1e-9, "A* agrees");

                var queries = new[] { new Query(91, 2, 279, 207), new Query(279, 207, 91, 2), new Query(-1, 0, 5, 5) };
                var costs = new double[3];
                var statuses = new Status[3];
                m.FindPaths(queries, costs, statuses, 2);
                Check(statuses[0] == Status.Ok && statuses[1] == Status.Ok && Math.Abs(costs[1] - cost) < 1e-9, "batch");
                Check(statuses[2] == Status.OutOfBounds, "batch failure: " + statuses[2]);

                using (var copy = m.Copy())
                    Check(copy.Width == m.Width && copy.IsPreprocessed, "copy");

                // The batch with paths: each the one-shot query's path.
                var paths = new[] { new Path(), new Path(), new Path() };
                try
                {
                    m.FindPaths(queries, paths, costs, statuses);
                    using (var one = m.FindPath(279, 207, 91, 2))
                        Check(SamePoints(paths[1].Points, one.Points) && Near(paths[1].Cost, costs[1]), "batch path");
                    Check(paths[2].Count == 0 && statuses[2] == Status.OutOfBounds, "batch path failure");
                    var twice = new[] { paths[0], paths[0], null };
                    try { m.FindPaths(queries, twice, costs, statuses); Check(false, "one path twice"); }
                    catch (ArgumentException) { }
                }
                finally { foreach (Path p in paths) p.Dispose(); }

                Slicing(m);
                Requests(m);
            }

            Decomposition();
            ComponentsAndNearest();
            Agents();
            Smoothing();

            // A handle is released once: Dispose twice is harmless, a
            // forgotten map is freed by the finalizer.
            var d = new Map(4, 4);
            d.Dispose();
            d.Dispose();
            Check(d.IsDisposed, "disposed");
            for (int i = 0; i < 100; i++) new Map(8, 8);
            GC.Collect();
            GC.WaitForPendingFinalizers();

            Console.WriteLine("ok: " + checks + " checks, librsr " + Rsr.Version);
            return 0;
        }
        catch (Exception e)
        {
            Console.Error.WriteLine("FAIL: " + e);
            return 1;
        }
    }
}
