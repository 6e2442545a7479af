import { describe, expect, test } from 'vitest';
import { poseOffsets } from '../../src/render';
import { crowdSpan } from '../../src/scene';

describe('poseOffsets', () => {
  const names = ['hip_x', 'hip_y', 'knee_l_x', 'knee_l_y', 'knee_r_x', 'knee_r_y', 'toe_l_x', 'toe_l_y', 'toe_r_x', 'toe_r_y', 'neck_x', 'neck_y', 'head_x', 'head_y', 'elbow_l_x', 'elbow_l_y', 'elbow_r_x', 'elbow_r_y', 'hand_l_x', 'hand_l_y', 'hand_r_x', 'hand_r_y', 'heel_l_x', 'heel_l_y', 'heel_r_x', 'heel_r_y', 'ankle_l_x', 'ankle_l_y', 'ankle_r_x', 'ankle_r_y', 'contact_l', 'contact_r'];

  test('finds every body point and contact by name, wherever the core puts it', () => {
    const o = poseOffsets(names);
    expect([o.hip, o.kneeL, o.toeR, o.head, o.handR, o.heelL, o.ankleR, o.contactL, o.contactR]).toEqual([0, 2, 8, 12, 20, 22, 28, 30, 31]);
    // Another order (a future body may add points): the offsets follow the names.
    const moved = [...names.slice(30), ...names.slice(0, 30)];
    const m = poseOffsets(moved);
    expect([m.contactL, m.contactR, m.hip, m.handR]).toEqual([0, 1, 2, 22]);
  });

  test('a pose without a point, or with x and y apart, is refused with the name', () => {
    expect(() => poseOffsets(names.filter((n) => !n.startsWith('head')))).toThrow(/head_x/);
    const swapped = [...names];
    [swapped[0], swapped[1]] = [swapped[1], swapped[0]];
    expect(() => poseOffsets(swapped)).toThrow(/hip_y/);
  });
});

describe('crowdSpan', () => {
  test('reads each walker\'s hip height where the pose layout puts it', () => {
    // Three walkers of 3 values each, the hip's height last (not at offset 1).
    const poses = new Float32Array([9, 9, 0.9, 9, 9, 0.8, 9, 9, 0.95]);
    const s = crowdSpan([{ count: 3, poses, hips: new Float64Array([1, -2, 3]) }], 3, 2);
    expect([s.lo, s.hi]).toEqual([-2, 3]);
    expect(s.lowHip).toBe(Math.fround(0.8));
  });
});
