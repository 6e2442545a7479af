// CpgwalkWalker.cs: a Unity MonoBehaviour that walks a humanoid character with libcpgwalk.
// Sample code, not built here (it needs UnityEngine); docs/c-api.md, "Unity", says how to set
// it up. Put Cpgwalk.cs beside it and the native library in Assets/Plugins.
//
// Each frame it advances the simulation by whole time steps to keep up with Time.time, reads the
// skeleton pose (local rotations of the humanoid: 17 joints, 19 with feet, LeftToeBase and
// RightToeBase at the toes; T-pose rest, right-handed: Y up, +Z
// forward, +X the character's left), converts it to Unity's left-handed frame (+X right) and
// applies it to the Animator's humanoid bones as a change from the rig's own T-pose, so any
// humanoid rig works whatever its bones' rest orientations. The forward travel becomes root
// motion of this GameObject (or is dropped, in place); the vertical bob moves the hips.
// SPDX-License-Identifier: MIT OR Apache-2.0
using System.Collections.Generic;
using Cpgwalk;
using UnityEngine;

[RequireComponent(typeof(Animator))]
public class CpgwalkWalker : MonoBehaviour
{
    [Tooltip("A walker scenario (TOML text, e.g. scenarios/paper/fig08_flat_arms.toml saved as .txt)")]
    public TextAsset scenario;
    [Tooltip("Move this GameObject forward with the walk; off: walk in place")]
    public bool rootMotion = true;
    [Tooltip("Simulated seconds per real second")]
    [Range(0f, 2f)] public float timeScale = 1f;
    [Tooltip("At most this many simulation steps per frame (a hitch is not caught up beyond it)")]
    public int maxStepsPerFrame = 200;

    /// <summary>The simulation, for live control from other scripts: Sim.Set("hips", "c", 1.8),
    /// Sim.Push("LH", 0.5, 0.1), Sim.SetControl("auto"), Sim.SetTerrain("[terrain]\ncourse = [...]").</summary>
    public CpgwalkSim Sim { get; private set; }

    static readonly Dictionary<string, HumanBodyBones> Bones = new Dictionary<string, HumanBodyBones>
    {
        { "Hips", HumanBodyBones.Hips }, { "Spine", HumanBodyBones.Spine }, { "Neck", HumanBodyBones.Neck }, { "Head", HumanBodyBones.Head },
        { "LeftUpLeg", HumanBodyBones.LeftUpperLeg }, { "LeftLeg", HumanBodyBones.LeftLowerLeg }, { "LeftFoot", HumanBodyBones.LeftFoot },
        { "RightUpLeg", HumanBodyBones.RightUpperLeg }, { "RightLeg", HumanBodyBones.RightLowerLeg }, { "RightFoot", HumanBodyBones.RightFoot },
        { "LeftToeBase", HumanBodyBones.LeftToes }, { "RightToeBase", HumanBodyBones.RightToes }, // walkers with feet
        { "LeftArm", HumanBodyBones.LeftUpperArm }, { "LeftForeArm", HumanBodyBones.LeftLowerArm }, { "LeftHand", HumanBodyBones.LeftHand },
        { "RightArm", HumanBodyBones.RightUpperArm }, { "RightForeArm", HumanBodyBones.RightLowerArm }, { "RightHand", HumanBodyBones.RightHand },
    };

    Transform[] bones;        // per cpgwalk joint, null where the rig has no such bone
    Quaternion[] restWorld;   // each bone's T-pose rotation relative to this GameObject
    Quaternion[] world;       // scratch: the pose's rotations relative to the character
    double[] root = new double[3], local, positions;
    double clock;             // simulated time wanted
    float scale = 1f, lastZ;
    Vector3 hipsRest;
    int hipsIndex;

    void Start()
    {
        Sim = new CpgwalkSim(scenario.text); // throws CpgwalkException with the key and line on a bad scenario
        if (!Sim.IsWalker) throw new UnityException("CpgwalkWalker needs a walker scenario");
        if (System.Array.IndexOf(Sim.JointNames, "Hips") < 0) throw new UnityException("the skeleton has no Hips joint");
        var animator = GetComponent<Animator>();
        int n = Sim.JointNames.Length;
        bones = new Transform[n];
        restWorld = new Quaternion[n];
        world = new Quaternion[n];
        local = new double[4 * n];
        positions = new double[3 * n];
        // Call this with the rig in its T-pose (the avatar's "Enforce T-Pose"): the model's rest pose.
        var inv = Quaternion.Inverse(transform.rotation);
        for (int i = 0; i < n; i++)
        {
            if (Bones.TryGetValue(Sim.JointNames[i], out var hb)) bones[i] = animator.GetBoneTransform(hb);
            if (bones[i] != null) restWorld[i] = inv * bones[i].rotation;
        }
        hipsIndex = System.Array.IndexOf(Sim.JointNames, "Hips");
        var hips = animator.GetBoneTransform(HumanBodyBones.Hips);
        hipsRest = transform.InverseTransformPoint(hips.position);
        // Metres of the model to the rig's units: the ratio of the leg lengths.
        var up = animator.GetBoneTransform(HumanBodyBones.LeftUpperLeg);
        var knee = animator.GetBoneTransform(HumanBodyBones.LeftLowerLeg);
        var foot = animator.GetBoneTransform(HumanBodyBones.LeftFoot);
        double modelLeg = 0;
        for (int i = 0; i < n; i++)
            if (Sim.JointNames[i] == "LeftLeg" || Sim.JointNames[i] == "LeftFoot") modelLeg -= Sim.JointOffset(i)[1];
        float rigLeg = Vector3.Distance(up.position, knee.position) + Vector3.Distance(knee.position, foot.position);
        if (modelLeg > 0) scale = rigLeg / (float)modelLeg;
        animator.enabled = false; // the walk drives the bones, not an animation controller
    }

    void Update()
    {
        clock += Time.deltaTime * timeScale;
        long steps = (long)((clock - Sim.Time) / Sim.Dt);
        if (steps > maxStepsPerFrame) { steps = maxStepsPerFrame; clock = Sim.Time + steps * Sim.Dt; }
        if (steps > 0) Sim.Step((uint)steps); // throws on a fault (Status.Fault): Sim.Reset() starts over
    }

    void LateUpdate()
    {
        Sim.Pose(root, local);
        for (int i = 0; i < world.Length; i++)
        {
            // Right-handed (+X left) to Unity's left-handed (+X right): mirror X.
            var q = new Quaternion((float)local[4 * i], -(float)local[4 * i + 1], -(float)local[4 * i + 2], (float)local[4 * i + 3]);
            int p = Sim.JointParents[i];
            world[i] = p < 0 ? q : world[p] * q;
            if (bones[i] != null) bones[i].rotation = transform.rotation * world[i] * restWorld[i];
        }
        // The hips, found by name: the model's hip height above its ground is the rig's; the
        // forward travel is root motion.
        Sim.JointPositions(positions);
        int h = 3 * hipsIndex;
        float z = (float)positions[h + 2] * scale;
        if (rootMotion) transform.position += transform.forward * (z - lastZ);
        lastZ = z;
        var hips = hipsIndex < 0 ? null : bones[hipsIndex];
        if (hips != null)
            hips.position = transform.TransformPoint(new Vector3(-(float)positions[h] * scale, (float)positions[h + 1] * scale, 0f) + new Vector3(hipsRest.x, 0f, hipsRest.z));
    }

    void OnDestroy()
    {
        Sim?.Dispose();
        Sim = null;
    }
}
