//! The walker's pose on the export crate's humanoid skeleton (`cpgwalk_export::skeleton`, the
//! one the BVH and glTF files use), for driving a runtime rig: the joints (names, parents,
//! rest offsets) and, per step, the root position and each joint's local rotation.
//!
//! Axes are the skeleton's: Y up, the character faces +Z, its left is +X (right-handed, as
//! glTF); metres; rest pose a T-pose with every rest rotation the identity.

use crate::ffi::Fail;
use crate::handle::{with_ref, CpgwalkSim};
use cpgwalk::Sim;
use cpgwalk_export::clip::Frame;
use cpgwalk_export::skeleton::SkeletonPose;
use std::os::raw::{c_char, c_int};
use std::ptr;

/// Number of skeleton joints (0 for a network or NULL).
///
/// # Safety
/// `sim` NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn cpgwalk_sim_joints(sim: *const CpgwalkSim) -> usize {
    // SAFETY: the caller's contract.
    unsafe { sim.as_ref() }.map_or(0, |h| h.joint_names.len())
}

/// Bone name of joint `i` (`Hips`, `LeftUpLeg`, …; owned by the handle); NULL if out of range.
///
/// # Safety
/// `sim` NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn cpgwalk_sim_joint_name(sim: *const CpgwalkSim, i: usize) -> *const c_char {
    // SAFETY: the caller's contract.
    unsafe { sim.as_ref() }.and_then(|h| h.joint_names.get(i)).map_or(ptr::null(), |c| c.as_ptr())
}

/// Parent of joint `i` (parents come before children), -1 for the root, -2 if out of range.
///
/// # Safety
/// `sim` NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn cpgwalk_sim_joint_parent(sim: *const CpgwalkSim, i: usize) -> c_int {
    // SAFETY: the caller's contract.
    let j = unsafe { sim.as_ref() }.and_then(|h| h.skeleton.as_ref()).and_then(|s| s.joints.get(i));
    j.map_or(-2, |j| j.parent.map_or(-1, |p| p as c_int))
}

/// Rest offset of joint `i` from its parent (x, y, z; m) into `out[3]`. 0, or an error code.
///
/// # Safety
/// `sim` NULL or a live handle; `out` NULL or 3 writable doubles.
#[no_mangle]
pub unsafe extern "C" fn cpgwalk_sim_joint_offset(sim: *const CpgwalkSim, i: usize, out: *mut f64) -> c_int {
    // SAFETY: forwarded.
    unsafe {
        with_ref(sim, ptr::null_mut(), 0, |h| {
            let sk = h.skeleton()?;
            let j = sk.joints.get(i).ok_or(Fail::Range("i", i, sk.joints.len()))?;
            write(out, 3, 3, "out", &j.offset)
        })
    }
}

/// The current pose: the root (`Hips`) position (x, y, z; m) into `root[3]` and every joint's
/// rotation relative to its parent as a unit quaternion (x, y, z, w) into `rotations`, which
/// holds `len >= 4 * cpgwalk_sim_joints(sim)` doubles. 0, or an error code (a network has no
/// pose: `CPGWALK_ERR_INVALID`).
///
/// # Safety
/// `sim` NULL or a live handle; `root` NULL or 3 writable doubles; `rotations` NULL or `len`.
#[no_mangle]
pub unsafe extern "C" fn cpgwalk_sim_pose(sim: *const CpgwalkSim, root: *mut f64, rotations: *mut f64, len: usize) -> c_int {
    // SAFETY: forwarded.
    unsafe {
        with_ref(sim, ptr::null_mut(), 0, |h| {
            let pose = current_pose(h)?;
            let q: Vec<f64> = pose.local.iter().flat_map(|q| [q.x, q.y, q.z, q.w]).collect();
            write(root, 3, 3, "root", &pose.root)?;
            write(rotations, len, q.len(), "rotations", &q)
        })
    }
}

/// World positions of every joint in the current pose (x, y, z per joint; m) into `out`,
/// which holds `len >= 3 * cpgwalk_sim_joints(sim)` doubles: the forward kinematics of
/// `cpgwalk_sim_pose`, to check a rig against. 0, or an error code.
///
/// # Safety
/// `sim` NULL or a live handle; `out` NULL or `len` writable doubles.
#[no_mangle]
pub unsafe extern "C" fn cpgwalk_sim_joint_positions(sim: *const CpgwalkSim, out: *mut f64, len: usize) -> c_int {
    // SAFETY: forwarded.
    unsafe {
        with_ref(sim, ptr::null_mut(), 0, |h| {
            let p: Vec<f64> = h.skeleton()?.world_positions(&current_pose(h)?).into_iter().flatten().collect();
            write(out, len, p.len(), "out", &p)
        })
    }
}

/// The skeleton pose of the walker's current state.
fn current_pose(h: &CpgwalkSim) -> Result<SkeletonPose, Fail> {
    let sk = h.skeleton()?;
    let Sim::Walker { state, .. } = &h.sim else { return Err(Fail::Invalid("not a walker".into())) };
    let frame = Frame { t: h.sim.t(), hip: [state.hip.x, state.hip.y], angles: state.angles };
    Ok(sk.pose(&frame))
}

/// Copies `v` (`need` values) to `out` of `len`, after the NULL and size checks.
///
/// # Safety
/// `out` NULL or `len` writable doubles.
unsafe fn write(out: *mut f64, len: usize, need: usize, arg: &'static str, v: &[f64]) -> Result<(), Fail> {
    if out.is_null() {
        return Err(Fail::Null(arg));
    }
    if len < need {
        return Err(Fail::Buffer(arg, len, need));
    }
    // SAFETY: `out` holds `len >= need = v.len()` doubles.
    unsafe { ptr::copy_nonoverlapping(v.as_ptr(), out, v.len().min(need)) };
    Ok(())
}
