// The side panel's sliders: what each one sets in the core (a PG parameter of some PGs, or a
// gait rule), its range, unit and tooltip.

export interface Slider {
  id: string;
  target: string;
  key: string;
  label: string;
  unit: string;
  min: number;
  max: number;
  step: number;
  tip: string;
  kind: 'pg' | 'gait';
  /** Owned by auto control (disabled then). */
  auto?: boolean;
  walkerOnly?: boolean;
}

export const PG_SLIDERS: Slider[] = [
  { id: 'c', target: '*', key: 'c', label: 'c', unit: 'rad (amplitude)', min: 0, max: 3, step: 0.01, kind: 'pg', auto: true, tip: 'Excitation c of all four PGs: scales the rhythm\'s amplitude θ_out in rad (longer steps), not its frequency. Shortcut ←/→ (±0.05).' },
  { id: 'k', target: '*', key: 'k', label: 'k', unit: 'N·m/rad', min: 0.5, max: 20, step: 0.1, kind: 'pg', auto: true, tip: 'Joint stiffness k of all PGs (M·α = k(θ_out − θ) − b·ω): higher = faster rhythm, higher cadence. Shortcut ↑/↓ (±0.5).' },
  { id: 'b', target: '*', key: 'b', label: 'b', unit: 'N·m·s/rad', min: 0, max: 5, step: 0.05, kind: 'pg', auto: true, tip: 'Joint damping b of all PGs.' },
  { id: 'M', target: '*', key: 'M', label: 'M', unit: 'kg·m²', min: 0.05, max: 2, step: 0.01, kind: 'pg', tip: 'Joint inertia M of all PGs: heavier = slower rhythm.' },
  { id: 'T1', target: '*', key: 'T1', label: 'T1', unit: 's', min: 0.01, max: 0.3, step: 0.005, kind: 'pg', tip: 'Rise time constant T1 of the neurons.' },
  { id: 'T2', target: '*', key: 'T2', label: 'T2', unit: 's', min: 0.1, max: 2, step: 0.01, kind: 'pg', tip: 'Adaptation (fatigue) time constant T2 of the neurons.' },
  { id: 'B', target: '*', key: 'B', label: 'B', unit: 'no unit', min: 0, max: 6, step: 0.05, kind: 'pg', tip: 'Adaptation gain B.' },
  { id: 'W', target: '*', key: 'W', label: 'W', unit: 'no unit', min: 0, max: 6, step: 0.05, kind: 'pg', tip: 'Mutual inhibition W between the two neurons of a PG.' },
];

export const HIP_SLIDERS: Slider[] = [
  { id: 'LH.c', target: 'LH', key: 'c', label: 'left hip c', unit: 'rad', min: 0, max: 3, step: 0.01, kind: 'pg', auto: true, walkerOnly: true, tip: 'Excitation of the left hip PG only.' },
  { id: 'RH.c', target: 'RH', key: 'c', label: 'right hip c', unit: 'rad', min: 0, max: 3, step: 0.01, kind: 'pg', auto: true, walkerOnly: true, tip: 'Excitation of the right hip PG only.' },
  { id: 'LH.b', target: 'LH', key: 'b', label: 'left hip b', unit: 'N·m·s/rad', min: 0, max: 5, step: 0.05, kind: 'pg', auto: true, walkerOnly: true, tip: 'Damping of the left hip: lower on the higher footing (paper Fig. 13: 0.4 / 1.0).' },
  { id: 'RH.b', target: 'RH', key: 'b', label: 'right hip b', unit: 'N·m·s/rad', min: 0, max: 5, step: 0.05, kind: 'pg', auto: true, walkerOnly: true, tip: 'Damping of the right hip.' },
  { id: 'LH.k', target: 'LH', key: 'k', label: 'left hip k', unit: 'N·m/rad', min: 0.5, max: 20, step: 0.1, kind: 'pg', auto: true, walkerOnly: true, tip: 'Stiffness of the left hip PG only.' },
  { id: 'RH.k', target: 'RH', key: 'k', label: 'right hip k', unit: 'N·m/rad', min: 0.5, max: 20, step: 0.1, kind: 'pg', auto: true, walkerOnly: true, tip: 'Stiffness of the right hip PG only.' },
];

export const GAIT_DEFAULTS: Record<string, number> = { k_f: 0.35, a_f: 0.3, hip_offset: 0.25 };
export const GAIT_SLIDERS: Slider[] = [
  { id: 'k_f', target: '', key: 'k_f', label: 'k_f', unit: 's', min: 0, max: 1, step: 0.01, kind: 'gait', walkerOnly: true, tip: 'Knee rule gain: knee flexion target k_f·(ω_hip + a_f).' },
  { id: 'a_f', target: '', key: 'a_f', label: 'a_f', unit: 'rad/s', min: -2, max: 2, step: 0.05, kind: 'gait', walkerOnly: true, tip: 'Knee rule bias a_f.' },
  { id: 'hip_offset', target: '', key: 'hip_offset', label: 'hip offset', unit: 'no unit', min: 0, max: 1, step: 0.01, kind: 'gait', walkerOnly: true, tip: 'Hip angle = θ + hip_offset·max(θ_out) over the recent window: leans the stride forward.' },
];
