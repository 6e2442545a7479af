// Walking styles in the viewer, pure (no DOM): the core's style list (presets, knobs with their
// ranges and units, target bounds: `Core.styleInfo`, from the wasm — nothing here is a copy of
// it), the panel's choice, the style TOML the core takes, and the choice's URL hash keys.

/** One style knob as the core describes it (crates/cpgwalk/src/style.rs `KNOBS`). */
export interface KnobInfo {
  name: string;
  min: number;
  max: number;
  /** The unit or scale, as the core words it. */
  unit: string;
  default: number;
}

/** The core's styles (`cw_style_info`). */
export interface StyleInfo {
  knobs: KnobInfo[];
  presets: { name: string; knobs: Record<string, number> }[];
  /** Widest speed target, m/s, and cadence target, steps/min. */
  speed: [number, number];
  cadence: [number, number];
  /** Longest blend, s. */
  max_ramp: number;
}

/** What the Style panel asks for: a preset, knob values that differ from it, targets, the blend time. */
export interface StyleChoice {
  preset: string;
  /** Knobs set away from the preset's value. */
  knobs: Record<string, number>;
  /** Speed target, m/s. */
  speed?: number;
  /** Cadence target, steps/min. */
  cadence?: number;
  /** Blend time, s (default 1). */
  ramp: number;
}

export const DEFAULT_RAMP = 1;

export const neutralChoice = (): StyleChoice => ({ preset: 'neutral', knobs: {}, ramp: DEFAULT_RAMP });

const num = (x: number) => (Number.isInteger(x) ? `${x}.0` : String(x));

/** The TOML the core's blend takes (`Sim::blend_style_toml`): `style = { preset = …, knob = … }`, `speed`, `cadence`. */
export function styleToml(ch: StyleChoice): string {
  const knobs = Object.entries(ch.knobs).map(([k, v]) => `, ${k} = ${num(v)}`).join('');
  const lines = [`style = { preset = ${JSON.stringify(ch.preset)}${knobs} }`];
  if (ch.speed !== undefined) lines.push(`speed = ${num(ch.speed)}`);
  if (ch.cadence !== undefined) lines.push(`cadence = ${num(ch.cadence)}`);
  return lines.join('\n') + '\n';
}

/** The knob values a choice walks with: the preset's, then its overrides. */
export function knobValues(info: StyleInfo, ch: StyleChoice): Record<string, number> {
  const p = info.presets.find((x) => x.name === ch.preset);
  return { ...(p?.knobs ?? {}), ...ch.knobs };
}

/** A choice with knob `name` at `v`: kept only where it differs from the preset. */
export function withKnob(info: StyleInfo, ch: StyleChoice, name: string, v: number): StyleChoice {
  const knobs = { ...ch.knobs };
  const p = info.presets.find((x) => x.name === ch.preset);
  if (p && p.knobs[name] === v) delete knobs[name];
  else knobs[name] = v;
  return { ...ch, knobs };
}

/** The hash keys of a choice: `style`, `style.KNOB`, `style.speed`, `style.cadence`, `style.ramp`. */
export function styleHash(ch: StyleChoice, q: URLSearchParams): void {
  q.set('style', ch.preset);
  for (const [k, v] of Object.entries(ch.knobs)) q.set(`style.${k}`, String(v));
  if (ch.speed !== undefined) q.set('style.speed', String(ch.speed));
  if (ch.cadence !== undefined) q.set('style.cadence', String(ch.cadence));
  if (ch.ramp !== DEFAULT_RAMP) q.set('style.ramp', String(ch.ramp));
}

const NAME = /^[a-z][a-z0-9_]*$/;

/**
 * The choice a hash holds (undefined without `style`). Names are only checked for their form
 * here: the core refuses an unknown preset or knob, or a value out of range, naming it.
 */
export function styleFromHash(q: URLSearchParams): StyleChoice | undefined {
  const preset = q.get('style');
  if (preset === null || !NAME.test(preset)) return undefined;
  const ch: StyleChoice = { preset, knobs: {}, ramp: DEFAULT_RAMP };
  for (const [key, raw] of q) {
    const m = /^style\.([a-z][a-z0-9_]*)$/.exec(key);
    const v = raw.trim() === '' ? NaN : Number(raw);
    if (!m || !Number.isFinite(v)) continue;
    if (m[1] === 'speed') ch.speed = v;
    else if (m[1] === 'cadence') ch.cadence = v;
    else if (m[1] === 'ramp') ch.ramp = v;
    else ch.knobs[m[1]] = v;
  }
  return ch;
}
