// The side panel: sliders for the PGs, the hips and the gait rules, control mode, push, terrain,
// crowd and the key list; and syncControls, which shows the core's current values in them.

import type { App } from './app';
import { button, el, fmt } from './dom';
import { GAIT_DEFAULTS, GAIT_SLIDERS, HIP_SLIDERS, PG_SLIDERS, type Slider } from './sliders';
import { TERRAIN_KINDS, type TerrainChoice, type TerrainKind } from './terrain';

export function buildControls(app: App): void {
  const box = document.getElementById('controls')!;
  const slider = (s: Slider) => {
    const input = el('input', { type: 'range', min: String(s.min), max: String(s.max), step: String(s.step), id: `in-${s.id}`, title: `${s.tip}${s.unit ? ` Unit: ${s.unit}.` : ''}` });
    const out = el('output', { id: `out-${s.id}` });
    input.addEventListener('input', () => {
      const v = Number(input.value);
      if (s.kind === 'pg') app.set(s.target, s.key, v);
      else app.setGait(s.key, v);
    });
    app.inputs.set(s.id, { input, out, s });
    const label = el('label', { for: input.id, text: s.label });
    if (s.unit) label.append(el('span', { class: 'unit', text: s.unit }));
    return el('div', { class: 'row', title: input.title }, label, input, out);
  };
  const section = (title: string, tip: string, ...kids: Node[]) => box.append(el('h2', { text: title, title: tip }), ...kids);

  section('Pattern generators (all four)', 'Parameters of every PG; changes apply from the next step, live', ...PG_SLIDERS.map(slider));
  section('Per hip (uneven ground)', 'The hip PGs one at a time: e.g. lower b on the higher footing (paper Fig. 13)', ...HIP_SLIDERS.map(slider));
  section('Gait rules', 'The walker\'s knee rule and hip offset (walker.gait in the scenario format)', ...GAIT_SLIDERS.map(slider));

  const manual = el('input', { type: 'radio', name: 'control', id: 'control-manual', value: 'manual', title: 'Manual: c, k and b are yours' });
  const auto = el('input', { type: 'radio', name: 'control', id: 'control-auto', value: 'auto', title: 'Auto: the terrain-adaptive controller sets c, k and b from the ground ahead' });
  manual.addEventListener('change', () => app.setControl('manual'));
  auto.addEventListener('change', () => app.setControl('auto'));
  section('Control', 'Who sets c, k and b', el('div', { class: 'buttons' }, el('label', { title: manual.title }, manual, 'manual'), el('label', { title: auto.title }, auto, 'auto')));

  const target = el('select', { id: 'push-target', title: 'Which PGs the push goes into' }, ...['hips', 'LH', 'RH', '*'].map((t) => el('option', { value: t, text: t === '*' ? 'all PGs' : t })));
  const pv = el('input', { id: 'push-value', class: 'num', type: 'number', value: '0.6', step: '0.1', title: 'Push size: added to the feedback f of the PGs, rad' });
  const pd = el('input', { id: 'push-duration', class: 'num', type: 'number', value: '0.2', step: '0.05', min: '0', title: 'Push duration, s' });
  section('Push (disturbance, paper Fig. 4)', 'Adds a value to the PGs\' feedback for a moment: watch the rhythm recover',
    el('div', { class: 'buttons' }, target, pv, el('span', { text: 'rad' }), pd, el('span', { text: 's' })),
    el('div', { class: 'buttons' }, button('Push +', 'Push forward (shortcut p)', () => pushButton(app, 1), 'push-plus'), button('Push −', 'Push backward', () => pushButton(app, -1), 'push-minus')));

  const kind = el('select', { id: 'terrain-kind', title: 'Ground ahead: the new ground starts just ahead of the walker, which adapts while walking' }, ...TERRAIN_KINDS.map((k) => el('option', { value: k, text: k === 'preset' ? "preset's own" : k.replace('_', ' ') })));
  const num = (id: string, label: string, unit: string, v: number, step: number, tip: string) => {
    const i = el('input', { id: `terrain-${id}`, class: 'num', type: 'number', value: String(v), step: String(step), title: `${tip} (${unit})` });
    return { i, row: el('div', { class: 'row', title: i.title }, el('label', { text: `${label} (${unit})` }), i, el('span')) };
  };
  const fields = {
    slope: num('slope', 'slope', '°', 5, 1, 'Slope angle, + uphill'),
    rise: num('rise', 'stair rise', 'm', 0.15, 0.01, 'Height of each stair'),
    run: num('run', 'stair run', 'm', 0.3, 0.01, 'Depth of each tread'),
    count: num('count', 'stairs', 'count', 15, 1, 'Number of stairs'),
    left: num('left', 'left height', 'm', 0.3, 0.05, 'Footing height under the left foot (uneven)'),
    right: num('right', 'right height', 'm', 0, 0.05, 'Footing height under the right foot (uneven)'),
  };
  const apply = () => {
    const ch: TerrainChoice = { ...app.terrainChoice, kind: kind.value as TerrainKind };
    for (const [k, f] of Object.entries(fields)) (ch as unknown as Record<string, number>)[k] = Number(f.i.value);
    app.setTerrain(ch);
  };
  kind.addEventListener('change', apply);
  section('Terrain', 'Pick and edit the ground', el('div', { class: 'buttons' }, kind, button('Apply', 'Lay the edited ground ahead of the walker', apply, 'terrain-apply')), ...Object.values(fields).map((f) => f.row));

  const n = el('input', { id: 'crowd-n', class: 'num', type: 'number', min: '1', max: '2000', value: String(app.crowdN), title: 'Number of walkers, 1–2000' });
  const range = (id: string, v: [number, number], tip: string) => [0, 1].map((j) => el('input', { id: `crowd-${id}${j}`, class: 'num', type: 'number', step: '0.1', value: String(v[j]), title: tip }));
  const cr = range('c', app.crowdC, 'Spread of c across the crowd (from, to)');
  const kr = range('k', app.crowdK, 'Spread of k across the crowd (from, to)');
  const start = () => {
    app.crowdN = Math.min(2000, Math.max(1, Math.round(Number(n.value))));
    app.crowdC = [Number(cr[0].value), Number(cr[1].value)];
    app.crowdK = [Number(kr[0].value), Number(kr[1].value)];
    app.startCrowd();
  };
  section('Crowd', 'Many walkers on the same ground with a spread of c and k, all stepped by one wasm call per frame',
    el('div', { class: 'buttons' }, el('span', { text: 'walkers' }), n, button('Start crowd', 'Start N walkers of the current preset and terrain', start, 'crowd-start'), button('Single walker', 'Back to one walker', () => app.stopCrowd(), 'crowd-stop')),
    el('div', { class: 'buttons' }, el('span', { text: 'c' }), ...cr, el('span', { text: 'k' }), ...kr));

  section('Keys', 'Keyboard shortcuts',
    el('div', { class: 'note', text: '' }, el('kbd', { text: 'space' }), ' pause  ', el('kbd', { text: '← →' }), ' c ∓0.05  ', el('kbd', { text: '↑ ↓' }), ' k ±0.5  ', el('kbd', { text: '.' }), ' step  ', el('kbd', { text: 'r' }), ' reset  ', el('kbd', { text: 'p' }), ' push  ', el('kbd', { text: 's' }), ' strobe  ', el('kbd', { text: 'w' }), ' look  ', el('kbd', { text: '[ ]' }), ' speed'),
    el('div', { class: 'note', text: 'Save TOML writes the session as a scenario; live gait, terrain and control changes are saved as whole-walk settings (a schedule cannot express them), so the replay matches up to the first such change.' }));
}

/** Shows the core's current values in the controls. */
export function syncControls(app: App): void {
  if (!app.sim) return;
  const walker = app.sim?.walker ?? true;
  const auto = walker && app.sim?.auto;
  for (const { input, out, s } of app.inputs.values()) {
    let v: number;
    if (s.kind === 'pg') v = app.sim.get(s.target === '*' ? (walker ? 'LH' : app.sim.pgNames[0]) : s.target, s.key);
    else {
      v = walker ? app.sim.gait(s.key) : NaN;
      if (Number.isNaN(v)) v = GAIT_DEFAULTS[s.key];
    }
    if (document.activeElement !== input) input.value = String(v);
    out.value = fmt(v, s.step < 0.01 ? 3 : 2);
    input.disabled = !!app.crowd || (s.walkerOnly && !walker) || (s.auto && auto) || false;
  }
  const m = document.getElementById('control-manual') as HTMLInputElement, a = document.getElementById('control-auto') as HTMLInputElement;
  m.checked = !auto;
  a.checked = !!auto;
  m.disabled = a.disabled = !walker || !!app.crowd;
  (document.getElementById('pause') as HTMLButtonElement).textContent = app.paused ? 'Run' : 'Pause';
  (document.getElementById('look') as HTMLSelectElement).value = app.look;
  (document.getElementById('strobe') as HTMLInputElement).checked = app.strobe;
  (document.getElementById('strobe-dt') as HTMLInputElement).value = String(app.strobeDt);
  (document.getElementById('terrain-kind') as HTMLSelectElement).value = app.terrainChoice.kind;
}

export function pushButton(app: App, sign: number): void {
  const v = Number((document.getElementById('push-value') as HTMLInputElement).value) * sign;
  const d = Number((document.getElementById('push-duration') as HTMLInputElement).value);
  const target = (document.getElementById('push-target') as HTMLSelectElement).value;
  app.push(app.sim.walker ? target : '*', v, d);
}
