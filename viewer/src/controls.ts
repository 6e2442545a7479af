// The side panel: sliders for the PGs, the hips and the gait rules, control mode, push, terrain,
// crowd and the key list. It acts through ControlActions only, and `Controls.sync` (subscribed
// by main.ts to the session and the view store, and run every few frames for scheduled changes)
// shows the core's current values and the view's accepted terrain in it.

import type { ControlActions } from './actions';
import { button, el, fmt } from './dom';
import type { Session } from './sim-session';
import { GAIT_DEFAULTS, GAIT_SLIDERS, HIP_SLIDERS, PG_SLIDERS, type Slider } from './sliders';
import { MAX_CROWD, type View } from './store';
import { neutralChoice, type StyleInfo } from './style';
import { StylePanel } from './style-panel';
import { TERRAIN_KINDS, type TerrainChoice, type TerrainKind } from './terrain';

type SliderRow = { input: HTMLInputElement; out: HTMLOutputElement; s: Slider };

/** The "Pattern generators" heading for a network of n PGs. */
export function pgSectionTitle(n: number): string {
  if (n === 1) return 'Pattern generator (the one PG)';
  if (n === 4) return 'Pattern generators (all four)';
  if (n === 2) return 'Pattern generators (both)';
  return `Pattern generators (all ${n})`;
}

/** A labelled number input: `<label>` text visible beside it, and the tooltip. */
function numField(id: string, label: string, value: string, attrs: Record<string, string>, tip: string): { input: HTMLInputElement; label: HTMLLabelElement } {
  const input = el('input', { id, class: 'num', type: 'number', value, title: tip, ...attrs });
  return { input, label: el('label', { for: id, class: 'field', title: tip }, label, input) };
}

export class Controls {
  readonly inputs = new Map<string, SliderRow>();
  private pgTitle!: HTMLElement;
  private terrainKind!: HTMLSelectElement;
  private terrainFields!: Record<string, HTMLInputElement>;
  private pushButtons: HTMLButtonElement[] = [];
  private style!: StylePanel;

  constructor(private readonly act: ControlActions, private readonly box: HTMLElement, crowd: View['crowd'], private readonly styles: StyleInfo) {
    this.build(crowd);
  }

  private slider(s: Slider): HTMLElement {
    const input = el('input', { type: 'range', min: String(s.min), max: String(s.max), step: String(s.step), id: `in-${s.id}`, title: `${s.tip}${s.unit ? ` Unit: ${s.unit}.` : ''}` });
    const out = el('output', { id: `out-${s.id}`, for: input.id });
    input.addEventListener('input', () => {
      const v = Number(input.value);
      if (s.kind === 'pg') this.act.set(s.target, s.key, v);
      else this.act.setGait(s.key, v);
    });
    this.inputs.set(s.id, { input, out, s });
    const label = el('label', { for: input.id, text: s.label });
    if (s.unit) label.append(el('span', { class: 'unit', text: s.unit }));
    return el('div', { class: 'row', title: input.title }, label, input, out);
  }

  private section(title: string, tip: string, ...kids: Node[]): HTMLElement {
    const h = el('h2', { text: title, title: tip });
    this.box.append(h, ...kids);
    return h;
  }

  private build(crowd: View['crowd']): void {
    this.pgTitle = this.section(pgSectionTitle(4), 'Parameters of every PG; changes apply from the next step, live', ...PG_SLIDERS.map((s) => this.slider(s)));
    this.section('Per hip (uneven ground)', 'The hip PGs one at a time: e.g. lower b on the higher footing (paper Fig. 13)', ...HIP_SLIDERS.map((s) => this.slider(s)));
    this.section('Gait rules', 'The walker\'s knee rule and hip offset (walker.gait in the scenario format)', ...GAIT_SLIDERS.map((s) => this.slider(s)));
    this.buildControl();
    this.style = new StylePanel(this.act, this.styles, this.box);
    this.buildPush();
    this.buildTerrain();
    this.buildCrowd(crowd);
    this.buildKeys();
  }

  private buildControl(): void {
    const manual = el('input', { type: 'radio', name: 'control', id: 'control-manual', value: 'manual', title: 'Manual: c, k and b are yours' });
    const auto = el('input', { type: 'radio', name: 'control', id: 'control-auto', value: 'auto', title: 'Auto: the terrain-adaptive controller sets c, k and b from the ground ahead' });
    manual.addEventListener('change', () => this.act.setControl('manual'));
    auto.addEventListener('change', () => this.act.setControl('auto'));
    this.section('Control', 'Who sets c, k and b', el('div', { class: 'buttons' }, el('label', { title: manual.title }, manual, 'manual'), el('label', { title: auto.title }, auto, 'auto')));
  }

  private buildPush(): void {
    const target = el('select', { id: 'push-target', title: 'Which PGs the push goes into' }, ...['hips', 'LH', 'RH', '*'].map((t) => el('option', { value: t, text: t === '*' ? 'all PGs' : t })));
    const pv = numField('push-value', 'size (rad)', '0.6', { step: '0.1' }, 'Push size: added to the feedback f of the PGs, rad');
    const pd = numField('push-duration', 'for (s)', '0.2', { step: '0.05', min: '0' }, 'Push duration, s');
    this.pushButtons = [button('Push +', 'Push forward (shortcut p)', () => this.act.pushFromPanel(1), 'push-plus'), button('Push −', 'Push backward', () => this.act.pushFromPanel(-1), 'push-minus')];
    this.section('Push (disturbance, paper Fig. 4)', 'Adds a value to the PGs\' feedback for a moment: watch the rhythm recover',
      el('div', { class: 'buttons' }, el('label', { for: target.id, class: 'field', title: target.title }, 'into', target), pv.label, pd.label),
      el('div', { class: 'buttons' }, ...this.pushButtons));
  }

  private buildTerrain(): void {
    const kind = el('select', { id: 'terrain-kind', title: 'Ground ahead: the new ground starts just ahead of the walker, which adapts while walking' }, ...TERRAIN_KINDS.map((k) => el('option', { value: k, text: k === 'preset' ? "preset's own" : k.replace('_', ' ') })));
    const num = (id: string, label: string, unit: string, v: number, step: number, tip: string) => {
      const i = el('input', { id: `terrain-${id}`, class: 'num', type: 'number', value: String(v), step: String(step), title: `${tip} (${unit})` });
      return { i, row: el('div', { class: 'row', title: i.title }, el('label', { for: i.id, text: `${label} (${unit})` }), i, el('span')) };
    };
    const fields = {
      slope: num('slope', 'slope', '°', 5, 1, 'Slope angle, + uphill'),
      rise: num('rise', 'stair rise', 'm', 0.15, 0.01, 'Height of each stair'),
      run: num('run', 'stair run', 'm', 0.3, 0.01, 'Depth of each tread'),
      count: num('count', 'stairs', 'count', 15, 1, 'Number of stairs'),
      left: num('left', 'left height', 'm', 0.3, 0.05, 'Footing height under the left foot (uneven)'),
      right: num('right', 'right height', 'm', 0, 0.05, 'Footing height under the right foot (uneven)'),
      seed: num('seed', 'random seed', 'whole number', 1, 1, 'Seed of the random course (random): the same seed, the same course; picking it starts the walk again on it'),
    };
    this.terrainKind = kind;
    this.terrainFields = Object.fromEntries(Object.entries(fields).map(([k, f]) => [k, f.i]));
    const apply = () => {
      const ch = { kind: kind.value as TerrainKind } as TerrainChoice;
      for (const [k, f] of Object.entries(fields)) (ch as unknown as Record<string, number>)[k] = Number(f.i.value);
      this.act.setTerrain(ch);
    };
    kind.addEventListener('change', apply);
    this.section('Terrain', 'Pick and edit the ground', el('div', { class: 'buttons' }, el('label', { for: kind.id, class: 'field', title: kind.title }, 'ground', kind), button('Apply', 'Lay the edited ground ahead of the walker', apply, 'terrain-apply')), ...Object.values(fields).map((f) => f.row));
  }

  private buildCrowd(crowd: View['crowd']): void {
    const n = numField('crowd-n', 'walkers', String(crowd.n), { min: '1', max: String(MAX_CROWD) }, `Number of walkers, 1–${MAX_CROWD}`);
    const range = (id: string, name: string, v: [number, number], tip: string) =>
      [0, 1].map((j) => numField(`crowd-${id}${j}`, `${name} ${j === 0 ? 'from' : 'to'}`, String(v[j]), { step: '0.1' }, `${tip} (${j === 0 ? 'from' : 'to'})`));
    const cr = range('c', 'c', crowd.c, 'Spread of c across the crowd');
    const kr = range('k', 'k', crowd.k, 'Spread of k across the crowd');
    const start = () =>
      this.act.startCrowd({
        n: Math.min(MAX_CROWD, Math.max(1, Math.round(Number(n.input.value)) || 1)),
        c: [Number(cr[0].input.value), Number(cr[1].input.value)],
        k: [Number(kr[0].input.value), Number(kr[1].input.value)],
      });
    this.section('Crowd', 'Many walkers on the same ground with a spread of c and k, all stepped by one wasm call per frame',
      el('div', { class: 'buttons' }, n.label, button('Start crowd', 'Start N walkers of the current preset and terrain', start, 'crowd-start'), button('Single walker', 'Back to one walker', () => this.act.stopCrowd(), 'crowd-stop')),
      el('div', { class: 'buttons' }, ...cr.map((f) => f.label), ...kr.map((f) => f.label)));
  }

  private buildKeys(): void {
    const k = (key: string, what: string) => [el('kbd', { text: key }), ` ${what}  `];
    this.section('Keys', 'Keyboard shortcuts (not while typing in a field; on a focused slider the arrows move that slider)',
      el('div', { class: 'note' }, ...k('space', 'pause'), ...k('← →', 'c ∓0.05'), ...k('↑ ↓', 'k ±0.5'), ...k('.', 'step'), ...k('r', 'reset'), ...k('p', 'push'), ...k('s', 'strobe'), ...k('w', 'look'), ...k('[ ]', 'speed')),
      el('div', { class: 'note', text: 'Save TOML writes the session as a scenario; live gait, terrain and control changes are saved as whole-walk settings (a schedule cannot express them), so the replay matches up to the first such change.' }));
  }

  /** Shows the core's current values (scheduled changes included) and the accepted terrain. */
  sync(session: Session, view: Readonly<View>): void {
    if (!session.loaded) return;
    const sim = session.sim, walker = sim.walker, crowd = view.crowd.on;
    const auto = walker && sim.auto;
    const first = session.firstPg();
    this.pgTitle.textContent = pgSectionTitle(session.pgNames().length);
    for (const { input, out, s } of this.inputs.values()) {
      let v: number;
      if (s.kind === 'pg') v = s.walkerOnly && !walker ? NaN : sim.get(s.target === '*' ? first : s.target, s.key);
      else {
        v = walker ? sim.gait(s.key) : NaN;
        if (Number.isNaN(v)) v = GAIT_DEFAULTS[s.key];
      }
      if (document.activeElement !== input && Number.isFinite(v)) input.value = String(v);
      out.value = fmt(v, s.step < 0.01 ? 3 : 2);
      input.disabled = crowd || (s.walkerOnly && !walker) || (s.auto && auto) || false;
    }
    const m = document.getElementById('control-manual') as HTMLInputElement, a = document.getElementById('control-auto') as HTMLInputElement;
    m.checked = !auto;
    a.checked = !!auto;
    m.disabled = a.disabled = !walker || crowd;
    for (const b of this.pushButtons) {
      b.disabled = crowd;
      b.title = crowd ? 'Pushes act on the single walker: go back to it (Single walker) to push' : b.id === 'push-plus' ? 'Push forward (shortcut p)' : 'Push backward';
    }
    // A crowd started from the hash or a link shows its own size.
    const n = document.getElementById('crowd-n') as HTMLInputElement | null;
    if (n && crowd && document.activeElement !== n) n.value = String(view.crowd.n);
    this.terrainKind.value = view.terrain.kind;
    this.terrainKind.disabled = !walker;
    // Under auto a style hands the controller its values (one live path, docs/styles.md).
    const why = !walker ? 'Off: a network scenario has no walker' : crowd ? 'Off in crowd mode (the crowd has its c and k spread)' : '';
    this.style.sync({ choice: session.live.style ?? neutralChoice(), disabled: why });
  }

  /** The push the panel's fields describe, forward (+1) or backward (−1). */
  pushFields(sign: 1 | -1): { target: string; value: number; duration: number } {
    const v = Number((document.getElementById('push-value') as HTMLInputElement).value) * sign;
    const d = Number((document.getElementById('push-duration') as HTMLInputElement).value);
    const target = (document.getElementById('push-target') as HTMLSelectElement).value;
    return { target, value: v, duration: d };
  }

  /** Shows a terrain choice's numbers in the fields (after a shared link set them). */
  showTerrain(ch: TerrainChoice): void {
    for (const [k, i] of Object.entries(this.terrainFields)) i.value = String((ch as unknown as Record<string, number>)[k]);
  }
}
