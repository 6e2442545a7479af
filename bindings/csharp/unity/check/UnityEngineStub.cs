// Declarations of the few UnityEngine types CpgwalkWalker.cs uses, with no behaviour, so that
// `make test-c` can compile the Unity sample with mcs (there is no Unity here). It checks only
// that the sample compiles against these signatures (taken from Unity's scripting API); it does
// not run it. Not for use in Unity, which has the real assembly.
namespace UnityEngine
{
    public class Object { }
    public class Component : Object { public Transform transform; public T GetComponent<T>() { return default(T); } }
    public class Behaviour : Component { public bool enabled; }
    public class MonoBehaviour : Behaviour { }
    public class TextAsset : Object { public string text; }
    public class UnityException : System.Exception { public UnityException(string message) : base(message) { } }
    public struct Vector3
    {
        public float x, y, z;
        public Vector3(float x, float y, float z) { this.x = x; this.y = y; this.z = z; }
        public static Vector3 operator +(Vector3 a, Vector3 b) { return a; }
        public static Vector3 operator *(Vector3 a, float d) { return a; }
        public static float Distance(Vector3 a, Vector3 b) { return 0; }
    }
    public struct Quaternion
    {
        public float x, y, z, w;
        public Quaternion(float x, float y, float z, float w) { this.x = x; this.y = y; this.z = z; this.w = w; }
        public static Quaternion Inverse(Quaternion rotation) { return rotation; }
        public static Quaternion operator *(Quaternion lhs, Quaternion rhs) { return lhs; }
    }
    public class Transform : Component
    {
        public Vector3 position; public Quaternion rotation; public Vector3 forward;
        public Vector3 TransformPoint(Vector3 position) { return position; }
        public Vector3 InverseTransformPoint(Vector3 position) { return position; }
    }
    public enum HumanBodyBones
    {
        Hips, LeftUpperLeg, RightUpperLeg, LeftLowerLeg, RightLowerLeg, LeftFoot, RightFoot, Spine, Chest, Neck, Head,
        LeftShoulder, RightShoulder, LeftUpperArm, RightUpperArm, LeftLowerArm, RightLowerArm, LeftHand, RightHand, LeftToes, RightToes,
    }
    public class Animator : Behaviour { public Transform GetBoneTransform(HumanBodyBones humanBoneId) { return null; } }
    public static class Time { public static float deltaTime; }
    public class TooltipAttribute : System.Attribute { public TooltipAttribute(string tooltip) { } }
    public class RangeAttribute : System.Attribute { public RangeAttribute(float min, float max) { } }
    public class RequireComponent : System.Attribute { public RequireComponent(System.Type requiredComponent) { } }
}
