// The side panel's Style section: a preset picker and the knobs (both as the core lists them:
// `Core.styleInfo`), speed and cadence targets, and the blend time. Picking a preset, letting
// go of a knob or changing a target blends the walk to it over the blend time (before the
// first step it is the walk's start style). It acts through `StyleActions` only.

import { el, fmt } from './dom';
import { DEFAULT_RAMP, knobValues, withKnob, type StyleChoice, type StyleInfo } from './style';

/** What the Style section can do. */
export interface StyleActions {
  /** Blends to a choice (at once before the first step); false if the core refused it. */
  blendStyle(ch: StyleChoice): boolean;
}

/** What the section shows: the accepted choice, and whether styles can be changed now. */
export interface StyleView {
  choice: StyleChoice;
  /** Why the section is disabled ('' when it is not). */
  disabled: string;
}

export class StylePanel {
  private preset: HTMLSelectElement;
  private knobs = new Map<string, { input: HTMLInputElement; out: HTMLOutputElement }>();
  private speed: HTMLInputElement;
  private cadence: HTMLInputElement;
  private ramp: HTMLInputElement;
  private choice: StyleChoice = { preset: 'neutral', knobs: {}, ramp: DEFAULT_RAMP };
  private shown = '';

  constructor(private readonly act: StyleActions, private readonly info: StyleInfo, box: HTMLElement) {
    this.preset = el('select', { id: 'style-preset', title: 'Walking style preset (the core\'s presets): blends the walk to it' }, ...info.presets.map((p) => el('option', { value: p.name, text: p.name.replace('_', ' ') })));
    this.preset.addEventListener('change', () => this.apply({ ...this.current(), preset: this.preset.value, knobs: {} }));
    const rows = info.knobs.map((k) => this.knobRow(k));
    const field = (id: string, label: string, range: [number, number], step: string, tip: string) => {
      const input = el('input', { id, class: 'num', type: 'number', step, min: String(+range[0].toFixed(3)), max: String(+range[1].toFixed(3)), placeholder: 'none', title: tip });
      return { input, label: el('label', { for: id, class: 'field', title: tip }, label, input) };
    };
    const sp = field('style-speed', 'speed (m/s)', info.speed, '0.05', `Speed target on flat ground, m/s (empty: none; the core says which speeds this style reaches, at most ${fmt(info.speed[0], 2)}–${fmt(info.speed[1], 2)})`);
    const cd = field('style-cadence', 'cadence (steps/min)', info.cadence, '1', `Cadence target, steps/min (empty: none; ${fmt(info.cadence[0], 0)}–${fmt(info.cadence[1], 0)})`);
    const rp = field('style-ramp', 'blend (s)', [0, info.max_ramp], '0.1', `Blend time of the next change, s (0–${info.max_ramp}; default ${DEFAULT_RAMP})`);
    [this.speed, this.cadence, this.ramp] = [sp.input, cd.input, rp.input];
    this.ramp.value = String(DEFAULT_RAMP);
    for (const f of [this.speed, this.cadence]) f.addEventListener('change', () => this.apply(this.current()));
    box.append(
      el('h2', { text: 'Style', title: 'Walking styles: a preset and a few knobs mapped onto the PGs (docs/styles.md)' }),
      el('div', { class: 'buttons' }, el('label', { for: this.preset.id, class: 'field', title: this.preset.title }, 'preset', this.preset), rp.label),
      ...rows,
      el('div', { class: 'buttons' }, sp.label, cd.label),
      el('div', { class: 'note', id: 'style-note', text: 'A change blends the PGs\' c, b, T1, T2 and M over the blend time (as a [[schedule]] style entry; Save TOML keeps it). Knee bend, knee lift and the gait times change only before the first step (Reset, then pick). Manual control only.' }),
    );
  }

  private knobRow(k: StyleInfo['knobs'][number]): HTMLElement {
    // A round step near 1/100 of the range, so that every preset's value lies on it.
    const step = 10 ** Math.floor(Math.log10((k.max - k.min) / 100));
    const input = el('input', { type: 'range', id: `style-${k.name}`, min: String(k.min), max: String(k.max), step: String(step), title: `${k.name}: ${k.min} to ${k.max} ${k.unit}, default ${k.default}. Blends on release.` });
    const out = el('output', { id: `style-out-${k.name}`, for: input.id });
    input.addEventListener('input', () => (out.value = fmt(Number(input.value), 2)));
    input.addEventListener('change', () => this.apply(withKnob(this.info, this.current(), k.name, Number(input.value))));
    this.knobs.set(k.name, { input, out });
    const label = el('label', { for: input.id, text: k.name.replace(/_/g, ' ') });
    label.append(el('span', { class: 'unit', text: k.unit.replace(/[()]/g, '') }));
    return el('div', { class: 'row', title: input.title }, label, input, out);
  }

  /** The accepted choice with the panel's targets and blend time. */
  private current(): StyleChoice {
    const v = (i: HTMLInputElement) => (i.value.trim() === '' ? undefined : Number(i.value));
    const ramp = v(this.ramp);
    return { ...this.choice, speed: v(this.speed), cadence: v(this.cadence), ramp: ramp ?? DEFAULT_RAMP };
  }

  private apply(ch: StyleChoice): void {
    if (!this.act.blendStyle(ch)) this.show(this.choice);
  }

  /** Shows the accepted choice and whether the section can be used. */
  sync(v: StyleView): void {
    this.choice = v.choice;
    if (document.activeElement !== this.preset) this.preset.value = v.choice.preset;
    // The fields show a newly accepted (or restored) choice; in between they keep what is typed.
    const shown = JSON.stringify(v.choice);
    if (shown !== this.shown) {
      this.shown = shown;
      const field = (i: HTMLInputElement, x: number | undefined) => (i.value = x === undefined ? '' : String(x));
      field(this.speed, v.choice.speed);
      field(this.cadence, v.choice.cadence);
      field(this.ramp, v.choice.ramp);
    }
    const values = knobValues(this.info, v.choice);
    for (const [name, { input, out }] of this.knobs) {
      if (document.activeElement !== input) input.value = String(values[name]);
      out.value = fmt(values[name], 2);
      input.disabled = !!v.disabled;
    }
    for (const f of [this.preset, this.speed, this.cadence, this.ramp]) {
      f.disabled = !!v.disabled;
      f.dataset.tip ??= f.title;
      f.title = v.disabled || f.dataset.tip;
    }
  }

  /** Puts the fields back to a choice (after the core refused a change). */
  private show(ch: StyleChoice): void {
    this.shown = '';
    this.sync({ choice: ch, disabled: '' });
  }
}
