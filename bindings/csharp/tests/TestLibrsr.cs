// SPDX-License-Identifier: MIT
// The C# binding against the real librsr (meson test csharp): a known
// path, the batch, exceptions with the library's message, and handles
// freed once. Exits non-zero on the first failed check.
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
            }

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
