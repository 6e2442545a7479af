// Cpgwalk.cs: the C# binding of libcpgwalk (bindings/c), P/Invoke as Unity uses it: one file,
// [DllImport("cpgwalk")] (libcpgwalk.so, cpgwalk.dll or libcpgwalk.dylib beside the player or in
// Assets/Plugins), Cdecl, blittable arguments only, strings passed and read as UTF-8 bytes (so it
// does not depend on the runtime's string marshalling), handles in a SafeHandle. No model logic:
// every number and every message comes from the library. See docs/c-api.md.
// SPDX-License-Identifier: MIT OR Apache-2.0
using System;
using System.Runtime.InteropServices;
using System.Text;
using Microsoft.Win32.SafeHandles;

namespace Cpgwalk
{
    /// <summary>The library's return codes (CPGWALK_* in cpgwalk.h).</summary>
    public enum Status
    {
        Ok = 0, NullArgument = 1, InvalidUtf8 = 2, Invalid = 3, BufferTooSmall = 4, Fault = 5, OutOfRange = 6, Internal = 7,
    }

    /// <summary>A failed call: the library's code and message (which names the key, the value
    /// and what is allowed).</summary>
    public sealed class CpgwalkException : Exception
    {
        public Status Status { get; }
        public CpgwalkException(Status status, string message) : base(message) { Status = status; }
    }

    /// <summary>Gait numbers over the last few touchdowns (CpgwalkGaitStats).</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct GaitStats
    {
        public UIntPtr Steps;
        /// <summary>Length of the last step, m.</summary>
        public double StepLength;
        /// <summary>Steps per minute.</summary>
        public double Cadence;
        /// <summary>Forward speed, m/s.</summary>
        public double Speed;
    }

    /// <summary>The raw functions of cpgwalk.h.</summary>
    public static class Native
    {
#if (UNITY_IOS || UNITY_WEBGL) && !UNITY_EDITOR
        const string Lib = "__Internal"; // linked statically into the player (libcpgwalk.a)
#else
        const string Lib = "cpgwalk";
#endif
        const CallingConvention C = CallingConvention.Cdecl;

        [DllImport(Lib, CallingConvention = C)] public static extern IntPtr cpgwalk_version();
        [DllImport(Lib, CallingConvention = C)] public static extern SimHandle cpgwalk_sim_new([In] byte[] scenarioToml, [Out] byte[] err, UIntPtr errLen);
        [DllImport(Lib, CallingConvention = C)] public static extern void cpgwalk_sim_free(IntPtr sim);
        [DllImport(Lib, CallingConvention = C)] public static extern int cpgwalk_sim_step(SimHandle sim, uint steps);
        [DllImport(Lib, CallingConvention = C)] public static extern int cpgwalk_sim_reset(SimHandle sim);
        [DllImport(Lib, CallingConvention = C)] public static extern double cpgwalk_sim_time(SimHandle sim);
        [DllImport(Lib, CallingConvention = C)] public static extern ulong cpgwalk_sim_steps_taken(SimHandle sim);
        [DllImport(Lib, CallingConvention = C)] public static extern double cpgwalk_sim_dt(SimHandle sim);
        [DllImport(Lib, CallingConvention = C)] public static extern ulong cpgwalk_sim_total_steps(SimHandle sim);
        [DllImport(Lib, CallingConvention = C)] public static extern ulong cpgwalk_sim_sample_every(SimHandle sim);
        [DllImport(Lib, CallingConvention = C)] public static extern int cpgwalk_sim_is_walker(SimHandle sim);
        [DllImport(Lib, CallingConvention = C)] public static extern UIntPtr cpgwalk_sim_columns(SimHandle sim);
        [DllImport(Lib, CallingConvention = C)] public static extern IntPtr cpgwalk_sim_column_name(SimHandle sim, UIntPtr i);
        [DllImport(Lib, CallingConvention = C)] public static extern IntPtr cpgwalk_sim_column_index(SimHandle sim, [In] byte[] name);
        [DllImport(Lib, CallingConvention = C)] public static extern int cpgwalk_sim_row(SimHandle sim, [Out] double[] output, UIntPtr len);
        [DllImport(Lib, CallingConvention = C)] public static extern int cpgwalk_sim_set(SimHandle sim, [In] byte[] target, [In] byte[] param, double value, [Out] byte[] err, UIntPtr errLen);
        [DllImport(Lib, CallingConvention = C)] public static extern int cpgwalk_sim_get(SimHandle sim, [In] byte[] pg, [In] byte[] param, out double value, [Out] byte[] err, UIntPtr errLen);
        [DllImport(Lib, CallingConvention = C)] public static extern int cpgwalk_sim_push(SimHandle sim, [In] byte[] target, double value, double duration, [Out] byte[] err, UIntPtr errLen);
        [DllImport(Lib, CallingConvention = C)] public static extern IntPtr cpgwalk_sim_last_error(SimHandle sim);
        [DllImport(Lib, CallingConvention = C)] public static extern int cpgwalk_sim_set_terrain(SimHandle sim, [In] byte[] terrainToml, [Out] byte[] err, UIntPtr errLen);
        [DllImport(Lib, CallingConvention = C)] public static extern int cpgwalk_sim_set_control(SimHandle sim, [In] byte[] control, [Out] byte[] err, UIntPtr errLen);
        [DllImport(Lib, CallingConvention = C)] public static extern int cpgwalk_sim_set_gait(SimHandle sim, [In] byte[] key, double value, [Out] byte[] err, UIntPtr errLen);
        [DllImport(Lib, CallingConvention = C)] public static extern int cpgwalk_sim_gait_stats(SimHandle sim, out GaitStats stats);
        [DllImport(Lib, CallingConvention = C)] public static extern int cpgwalk_sim_gait(SimHandle sim, [In] byte[] key, out double value, [Out] byte[] err, UIntPtr errLen);
        [DllImport(Lib, CallingConvention = C)] public static extern int cpgwalk_sim_is_auto(SimHandle sim);
        [DllImport(Lib, CallingConvention = C)] public static extern int cpgwalk_sim_blend_style(SimHandle sim, [In] byte[] styleToml, double ramp, [Out] byte[] err, UIntPtr errLen);
        [DllImport(Lib, CallingConvention = C)] public static extern int cpgwalk_sim_start_style(SimHandle sim, [In] byte[] styleToml, [Out] byte[] err, UIntPtr errLen);
        [DllImport(Lib, CallingConvention = C)] public static extern UIntPtr cpgwalk_sim_joints(SimHandle sim);
        [DllImport(Lib, CallingConvention = C)] public static extern IntPtr cpgwalk_sim_joint_name(SimHandle sim, UIntPtr i);
        [DllImport(Lib, CallingConvention = C)] public static extern int cpgwalk_sim_joint_parent(SimHandle sim, UIntPtr i);
        [DllImport(Lib, CallingConvention = C)] public static extern int cpgwalk_sim_joint_offset(SimHandle sim, UIntPtr i, [Out] double[] output);
        [DllImport(Lib, CallingConvention = C)] public static extern int cpgwalk_sim_pose(SimHandle sim, [Out] double[] root, [Out] double[] rotations, UIntPtr len);
        [DllImport(Lib, CallingConvention = C)] public static extern int cpgwalk_sim_joint_positions(SimHandle sim, [Out] double[] output, UIntPtr len);

        /// <summary>A NUL-terminated UTF-8 copy of s (null stays null: the library reports it).</summary>
        public static byte[] Utf8(string s)
        {
            if (s == null) return null;
            var b = new byte[Encoding.UTF8.GetByteCount(s) + 1];
            Encoding.UTF8.GetBytes(s, 0, s.Length, b, 0);
            return b;
        }

        /// <summary>The UTF-8 string at p (null for NULL).</summary>
        public static string FromUtf8(IntPtr p)
        {
            if (p == IntPtr.Zero) return null;
            int n = 0;
            while (Marshal.ReadByte(p, n) != 0) n++;
            var b = new byte[n];
            Marshal.Copy(p, b, 0, n);
            return Encoding.UTF8.GetString(b);
        }

        /// <summary>The message in an error buffer.</summary>
        public static string FromUtf8(byte[] b)
        {
            int n = Array.IndexOf(b, (byte)0);
            return Encoding.UTF8.GetString(b, 0, n < 0 ? b.Length : n);
        }
    }

    /// <summary>The library's handle; freed exactly once, by Dispose or the finalizer.</summary>
    public sealed class SimHandle : SafeHandleZeroOrMinusOneIsInvalid
    {
        SimHandle() : base(true) { }
        protected override bool ReleaseHandle() { Native.cpgwalk_sim_free(handle); return true; }
    }

    /// <summary>A live simulation (a walker or a network) from scenario TOML. Independent of every
    /// other; usable from any thread, one call at a time. Errors throw CpgwalkException.</summary>
    public sealed class CpgwalkSim : IDisposable
    {
        const int ErrLen = 1024;
        readonly SimHandle h;
        readonly byte[] err = new byte[ErrLen];

        /// <summary>Column names of Row, as in trajectory.csv.</summary>
        public string[] Columns { get; }
        /// <summary>Skeleton bone names (Hips, LeftUpLeg, ...), parents first; empty for a network.</summary>
        public string[] JointNames { get; }
        /// <summary>Parent of each joint, -1 for the root.</summary>
        public int[] JointParents { get; }

        public static string Version => Native.FromUtf8(Native.cpgwalk_version());

        public CpgwalkSim(string scenarioToml)
        {
            h = Native.cpgwalk_sim_new(Native.Utf8(scenarioToml), err, (UIntPtr)ErrLen);
            if (h.IsInvalid) throw new CpgwalkException(Status.Invalid, Native.FromUtf8(err));
            Columns = new string[(int)Native.cpgwalk_sim_columns(h)];
            for (int i = 0; i < Columns.Length; i++) Columns[i] = Native.FromUtf8(Native.cpgwalk_sim_column_name(h, (UIntPtr)i));
            int nj = (int)Native.cpgwalk_sim_joints(h);
            JointNames = new string[nj];
            JointParents = new int[nj];
            for (int i = 0; i < nj; i++)
            {
                JointNames[i] = Native.FromUtf8(Native.cpgwalk_sim_joint_name(h, (UIntPtr)i));
                JointParents[i] = Native.cpgwalk_sim_joint_parent(h, (UIntPtr)i);
            }
        }

        public static CpgwalkSim FromFile(string path) => new CpgwalkSim(System.IO.File.ReadAllText(path));

        public bool IsWalker => Native.cpgwalk_sim_is_walker(h) != 0;
        /// <summary>Simulated time, s.</summary>
        public double Time => Native.cpgwalk_sim_time(h);
        /// <summary>The time step, s.</summary>
        public double Dt => Native.cpgwalk_sim_dt(h);
        public ulong StepsTaken => Native.cpgwalk_sim_steps_taken(h);
        /// <summary>Steps in the scenario's duration (what cpgwalk run simulates).</summary>
        public ulong TotalSteps => Native.cpgwalk_sim_total_steps(h);
        /// <summary>cpgwalk run writes a row at step 0 and every SampleEvery steps.</summary>
        public ulong SampleEvery => Native.cpgwalk_sim_sample_every(h);

        void Check(int code)
        {
            if (code != 0) throw new CpgwalkException((Status)code, Native.FromUtf8(Native.cpgwalk_sim_last_error(h)));
        }

        /// <summary>Advances steps time steps; throws (Status.Fault) if the state became non-finite.</summary>
        public void Step(uint steps = 1) => Check(Native.cpgwalk_sim_step(h, steps));
        /// <summary>Back to the start (live parameter changes and pushes are dropped).</summary>
        public void Reset() => Check(Native.cpgwalk_sim_reset(h));

        /// <summary>The current row into output (at least Columns.Length values; no allocation).</summary>
        public void Row(double[] output) => Check(Native.cpgwalk_sim_row(h, output, (UIntPtr)(output == null ? 0 : output.Length)));
        public double[] Row() { var r = new double[Columns.Length]; Row(r); return r; }
        public int ColumnIndex(string name) => Array.IndexOf(Columns, name);

        /// <summary>Sets PG parameter param (c, k, b, M, T1, T2, B, W) of target (a PG, "*", "hips", "shoulders").</summary>
        public void Set(string target, string param, double value) => Check(Native.cpgwalk_sim_set(h, Native.Utf8(target), Native.Utf8(param), value, err, (UIntPtr)ErrLen));
        public double Get(string pg, string param) { Check(Native.cpgwalk_sim_get(h, Native.Utf8(pg), Native.Utf8(param), out double v, err, (UIntPtr)ErrLen)); return v; }
        /// <summary>Adds value (rad) to the PGs' feedback for duration seconds.</summary>
        public void Push(string target, double value, double duration) => Check(Native.cpgwalk_sim_push(h, Native.Utf8(target), value, duration, err, (UIntPtr)ErrLen));
        /// <summary>Replaces the terrain with a [terrain] table (TOML text, the scenario file's keys).</summary>
        public void SetTerrain(string terrainToml) => Check(Native.cpgwalk_sim_set_terrain(h, Native.Utf8(terrainToml), err, (UIntPtr)ErrLen));
        /// <summary>"manual" or "auto" (terrain-adaptive c, k, b).</summary>
        public void SetControl(string control) => Check(Native.cpgwalk_sim_set_control(h, Native.Utf8(control), err, (UIntPtr)ErrLen));
        /// <summary>A gait rule walker.gait.KEY (the walk's style).</summary>
        public void SetGait(string key, double value) => Check(Native.cpgwalk_sim_set_gait(h, Native.Utf8(key), value, err, (UIntPtr)ErrLen));
        /// <summary>A gait rule's value in the running model (its default if the scenario leaves it out).</summary>
        public double Gait(string key) { Check(Native.cpgwalk_sim_gait(h, Native.Utf8(key), out double v, err, (UIntPtr)ErrLen)); return v; }
        /// <summary>Whether the walker is under auto control.</summary>
        public bool IsAuto => Native.cpgwalk_sim_is_auto(h) == 1;
        /// <summary>Blends over ramp seconds (0-60) to a style and/or targets, as TOML: style = "tired", speed = 1.4, cadence = 110 (docs/styles.md).</summary>
        public void BlendStyle(string styleToml, double ramp) => Check(Native.cpgwalk_sim_blend_style(h, Native.Utf8(styleToml), ramp, err, (UIntPtr)ErrLen));
        /// <summary>The same style and targets at once; before the first step the walk starts afresh with them.</summary>
        public void StartStyle(string styleToml) => Check(Native.cpgwalk_sim_start_style(h, Native.Utf8(styleToml), err, (UIntPtr)ErrLen));
        public GaitStats GaitStats { get { Check(Native.cpgwalk_sim_gait_stats(h, out GaitStats g)); return g; } }

        /// <summary>Rest offset of joint i from its parent (x, y, z; m; Y up, +Z forward, +X the character's left).</summary>
        public double[] JointOffset(int i) { var o = new double[3]; Check(Native.cpgwalk_sim_joint_offset(h, (UIntPtr)i, o)); return o; }
        /// <summary>The pose: root position (3) and each joint's local rotation (x, y, z, w; 4 per joint).</summary>
        public void Pose(double[] root, double[] rotations) => Check(Native.cpgwalk_sim_pose(h, root, rotations, (UIntPtr)(rotations == null ? 0 : rotations.Length)));
        /// <summary>World positions of the joints in the pose (3 per joint), to check a rig against.</summary>
        public void JointPositions(double[] output) => Check(Native.cpgwalk_sim_joint_positions(h, output, (UIntPtr)(output == null ? 0 : output.Length)));

        public void Dispose() => h.Dispose();
    }
}
