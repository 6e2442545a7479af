// Walk.cs: the C# console example of libcpgwalk. Runs a scenario through CpgwalkSim, sampling
// rows as `cpgwalk run` does, and compares every value bit for bit with the trajectory.csv that
// `cpgwalk run` wrote; with THREADS > 1 the same walk runs in that many threads at once, one
// CpgwalkSim each. Then a live change, the pose and an error.
//
//   mono Walk.exe SCENARIO.toml TRAJECTORY.csv [THREADS]
//
// Exit 0 when every row of every thread is bit-identical, 1 otherwise, 2 for bad arguments.
// Built with mcs and run under mono by `make test-c` (docs/c-api.md).
using System;
using System.Globalization;
using System.IO;
using System.Numerics;
using System.Threading;
using Cpgwalk;

public static class Walk
{
    /// The double nearest to the decimal text s, ties to even (exact, through BigInteger).
    /// Mono's double.Parse is not correctly rounded (a few values in a thousand of a trajectory
    /// come back one unit in the last place off), and the comparison must be exact.
    public static double ParseExact(string s)
    {
        int i = 0, exp = 0;
        bool neg = s[0] == '-';
        if (neg || s[0] == '+') i++;
        var m = BigInteger.Zero;
        bool frac = false;
        for (; i < s.Length && s[i] != 'e' && s[i] != 'E'; i++)
        {
            if (s[i] == '.') { frac = true; continue; }
            if (s[i] < '0' || s[i] > '9') throw new FormatException(s);
            m = m * 10 + (s[i] - '0');
            if (frac) exp--;
        }
        if (i < s.Length) exp += int.Parse(s.Substring(i + 1), CultureInfo.InvariantCulture);
        if (m.IsZero) return neg ? -0.0 : 0.0;
        BigInteger num = exp >= 0 ? m * BigInteger.Pow(10, exp) : m, den = exp >= 0 ? BigInteger.One : BigInteger.Pow(10, -exp);
        BigInteger lo = BigInteger.One << 52, hi = BigInteger.One << 53;
        // q = floor(num * 2^sh / den) with 2^52 <= q < 2^53 (fewer bits for a subnormal).
        int sh = 52 - 8 * (num.ToByteArray().Length - den.ToByteArray().Length);
        BigInteger q, r;
        for (;;)
        {
            q = BigInteger.DivRem(sh >= 0 ? num << sh : num, sh >= 0 ? den : den << -sh, out r);
            if (q >= hi) sh--; else if (q < lo && sh < 1074) sh++; else break;
        }
        if (sh > 1074) { sh = 1074; q = BigInteger.DivRem(num << sh, den, out r); }
        var twice = 2 * r;
        var d = sh >= 0 ? den : den << -sh;
        if (twice > d || (twice == d && !q.IsEven)) q += 1;
        if (q == hi) { q = lo; sh--; }
        long bits = q < lo ? (long)q : ((long)(52 - sh + 1023) << 52) | (long)(q - lo);
        double v = BitConverter.Int64BitsToDouble(bits);
        return neg ? -v : v;
    }

    static string[] names;
    static double[][] want;

    static void ReadCsv(string path)
    {
        var lines = File.ReadAllLines(path);
        names = lines[0].Split(',');
        want = new double[lines.Length - 1][];
        for (int i = 1; i < lines.Length; i++)
        {
            var cells = lines[i].Split(',');
            var row = new double[cells.Length];
            for (int j = 0; j < cells.Length; j++)
                row[j] = cells[j] == "l" ? 0.0 : cells[j] == "r" ? 1.0 : ParseExact(cells[j]);
            want[i - 1] = row;
        }
    }

    /// One walk, compared row by row: the number of rows that differ, or -1 on a wrong schema.
    static long Run(string toml, out long rows)
    {
        rows = 0;
        using (var sim = new CpgwalkSim(toml))
        {
            if (string.Join(",", sim.Columns) != string.Join(",", names)) return -1;
            var row = new double[sim.Columns.Length];
            ulong n = sim.TotalSteps, every = sim.SampleEvery;
            long bad = 0;
            for (ulong k = 0; k <= n; k++)
            {
                if (k > 0) sim.Step(1);
                if (k % every != 0) continue;
                if (rows >= want.Length) return bad + 1;
                sim.Row(row);
                var w = want[rows++];
                for (int j = 0; j < row.Length; j++)
                    if (BitConverter.DoubleToInt64Bits(row[j]) != BitConverter.DoubleToInt64Bits(w[j])) { bad++; break; }
            }
            return bad;
        }
    }

    /// The foot bones against the row: with feet (heel apart from toe) LeftFoot is at the ankle
    /// and LeftToeBase at the toe, as in the BVH and glb exports; with point feet LeftFoot is at
    /// the toe and there is no LeftToeBase. Within 1e-9 m in Z and Y (simulation x -> Z, y -> Y).
    static int CheckFeet(CpgwalkSim sim)
    {
        var row = sim.Row();
        Func<string, double> v = name => { int i = sim.ColumnIndex(name); return i < 0 ? double.NaN : row[i]; };
        bool feet = v("heel_l_x") != v("toe_l_x") || v("heel_l_y") != v("toe_l_y");
        int foot = Array.IndexOf(sim.JointNames, "LeftFoot"), toe = Array.IndexOf(sim.JointNames, "LeftToeBase");
        if (foot < 0 || feet != (toe >= 0)) return 1;
        var p = new double[3 * sim.JointNames.Length];
        sim.JointPositions(p);
        var pairs = feet ? new[] { Tuple.Create(foot, "ankle_l"), Tuple.Create(toe, "toe_l") } : new[] { Tuple.Create(foot, "toe_l") };
        double worst = 0;
        foreach (var pr in pairs)
        {
            double d = Math.Max(Math.Abs(p[3 * pr.Item1 + 2] - v(pr.Item2 + "_x")), Math.Abs(p[3 * pr.Item1 + 1] - v(pr.Item2 + "_y")));
            if (!(d <= 1e-9)) return 1; // NaN fails too
            worst = Math.Max(worst, d);
        }
        Console.WriteLine("  {0}: {1} joints, LeftFoot{2} within {3:E1} m of the row's points", feet ? "feet" : "point feet", sim.JointNames.Length,
            feet ? " (ankle) and LeftToeBase (toe)" : " (toe)", worst);
        return 0;
    }

    // Styles, gait rules and the control mode through the C ABI (a manual walker).
    static int StyleTour(CpgwalkSim sim)
    {
        int bad = 0;
        sim.SetControl("auto");
        bad |= sim.IsAuto ? 0 : 1;
        sim.SetControl("manual");
        bad |= sim.IsAuto ? 1 : 0;
        sim.BlendStyle("style = { preset = \"tired\", stride = 1.1 }", 1.0);
        sim.Step(1500);
        sim.SetGait("k_f", 0.5);
        bad |= sim.Gait("k_f") == 0.5 ? 0 : 1;
        try { sim.BlendStyle("style = \"jog\"", 1.0); bad = 1; }
        catch (CpgwalkException e) { Console.WriteLine("  blend to jog -> {0}: {1}", e.Status, e.Message); bad |= e.Status == Status.Invalid && e.Message.Contains("jog") ? 0 : 1; }
        Console.WriteLine("  blended to tired: t = {0:F3} s, {1:F2} m/s, k_f = {2}", sim.Time, sim.GaitStats.Speed, sim.Gait("k_f"));
        return bad;
    }

    static int Tour(string toml)
    {
        int bad = 0;
        using (var sim = new CpgwalkSim(toml))
        {
            if (sim.IsWalker)
            {
                sim.Step(3000);
                sim.SetControl("manual");
                sim.Set("hips", "c", 1.6);
                sim.Step(2000);
                var root = new double[3];
                var q = new double[4 * sim.JointNames.Length];
                sim.Pose(root, q);
                var g = sim.GaitStats;
                bad |= CheckFeet(sim);
                bad |= StyleTour(sim);
                Console.WriteLine("  t = {0:F3} s: {1:F1} steps/min, {2:F2} m/s; {3} joints, {4} at ({5:F3}, {6:F3}, {7:F3}) m",
                    sim.Time, g.Cadence, g.Speed, sim.JointNames.Length, sim.JointNames[0], root[0], root[1], root[2]);
            }
            try { sim.Set("*", "T1", -1.0); bad = 1; }
            catch (CpgwalkException e) { Console.WriteLine("  set T1 = -1 -> {0}: {1}", e.Status, e.Message); bad |= e.Status == Status.Invalid ? 0 : 1; }
            try { sim.Set(null, "c", 1.0); bad = 1; }
            catch (CpgwalkException e) { Console.WriteLine("  null target -> {0}: {1}", e.Status, e.Message); bad |= e.Status == Status.NullArgument ? 0 : 1; }
        }
        try { new CpgwalkSim("duration = \"long\"").Dispose(); bad = 1; }
        catch (CpgwalkException e) { Console.WriteLine("  bad scenario -> {0}", e.Message); }
        return bad;
    }

    static int Main(string[] args)
    {
        int threads = args.Length == 3 ? int.Parse(args[2]) : 1;
        if (args.Length < 2 || args.Length > 3 || threads < 1 || threads > 16)
        {
            Console.Error.WriteLine("usage: mono Walk.exe SCENARIO.toml TRAJECTORY.csv [THREADS]");
            return 2;
        }
        string toml = File.ReadAllText(args[0]);
        ReadCsv(args[1]);
        Console.WriteLine("libcpgwalk {0} from C#: {1}, {2} thread(s)", CpgwalkSim.Version, args[0], threads);
        var bad = new long[threads];
        var rows = new long[threads];
        var errors = new string[threads];
        var ts = new Thread[threads];
        for (int i = 0; i < threads; i++)
        {
            int me = i;
            ts[i] = new Thread(() =>
            {
                try { bad[me] = Run(toml, out rows[me]); }
                catch (Exception e) { errors[me] = e.Message; bad[me] = -1; }
            });
            ts[i].Start();
        }
        int failed = 0;
        for (int i = 0; i < threads; i++)
        {
            ts[i].Join();
            bool ok = bad[i] == 0 && rows[i] == want.Length;
            Console.WriteLine("  thread {0}: {1} of {2} rows x {3} columns, {4} differ{5}: {6}", i, rows[i], want.Length, names.Length,
                bad[i], errors[i] == null ? "" : ", " + errors[i], ok ? "bit-identical" : "FAILED");
            if (!ok) failed = 1;
        }
        failed |= Tour(toml);
        Console.WriteLine(failed != 0 ? "FAILED" : "ok");
        return failed;
    }
}
