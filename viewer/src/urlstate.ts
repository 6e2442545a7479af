// The URL hash holds the current preset, parameters, terrain and view, so a link restores them.
// Format: `#preset=paper/fig08_flat_arms&c=1.2&LH.b=0.4&gait.k_f=0.4&control=manual&style=tired&style.stride=1.1&terrain=slope&slope=5…`
// Unknown keys and values that are not finite numbers are ignored on reading.

import { MAX_CROWD } from './store';
import { styleFromHash, styleHash, type StyleChoice } from './style';
import { DEFAULT_TERRAIN, TERRAIN_KINDS, type TerrainChoice, type TerrainKind } from './terrain';

/** PG parameters the viewer sets, and the targets it sets them on. */
export const PARAMS = ['c', 'k', 'b', 'M', 'T1', 'T2', 'B', 'W'] as const;
export const TARGETS = ['*', 'LH', 'RH', 'LS', 'RS', 'hips', 'shoulders'] as const;
export const GAIT_KEYS = ['k_f', 'a_f', 'hip_offset'] as const;
export type Look = 'wire' | 'filled';

export interface ViewState {
  preset?: string;
  /** PG parameter values by `TARGET.param` ('*' written as 'all'), e.g. `*.c`, `LH.b`. */
  params: Record<string, number>;
  gait: Record<string, number>;
  control?: 'manual' | 'auto';
  /** The walking style the core accepted (the Style panel). */
  style?: StyleChoice;
  terrain?: TerrainChoice;
  speed?: number;
  look?: Look;
  strobe?: boolean;
  /** Strobe interval Δt, s (0.02–2; absent: the default 0.1). */
  strobeDt?: number;
  crowd?: number;
}

export function emptyState(): ViewState {
  return { params: {}, gait: {} };
}

const num = (s: string | null): number | undefined => {
  if (s === null || s.trim() === '') return undefined;
  const v = Number(s);
  return Number.isFinite(v) ? v : undefined;
};

const tkey = (t: string) => (t === '*' ? 'all' : t);

export function encodeHash(s: ViewState): string {
  const q = new URLSearchParams();
  if (s.preset) q.set('preset', s.preset);
  for (const [k, v] of Object.entries(s.params)) {
    const [target, param] = k.split('.');
    q.set(target === '*' ? param : `${tkey(target)}.${param}`, String(v));
  }
  for (const [k, v] of Object.entries(s.gait)) q.set(`gait.${k}`, String(v));
  if (s.control) q.set('control', s.control);
  if (s.style) styleHash(s.style, q);
  if (s.terrain && s.terrain.kind !== 'preset') {
    const t = s.terrain;
    q.set('terrain', t.kind);
    if (t.kind === 'slope') q.set('slope', String(t.slope));
    if (t.kind === 'stairs_up' || t.kind === 'stairs_down') {
      q.set('rise', String(t.rise));
      q.set('run', String(t.run));
      q.set('count', String(t.count));
    }
    if (t.kind === 'uneven') {
      q.set('left', String(t.left));
      q.set('right', String(t.right));
    }
    if (t.kind === 'random') q.set('seed', String(t.seed));
  }
  if (s.speed !== undefined) q.set('speed', String(s.speed));
  if (s.look) q.set('look', s.look);
  if (s.strobe) q.set('strobe', '1');
  if (s.strobeDt !== undefined) q.set('dt', String(s.strobeDt));
  if (s.crowd !== undefined) q.set('crowd', String(s.crowd));
  return '#' + q.toString();
}

export function decodeHash(hash: string): ViewState {
  const q = new URLSearchParams(hash.replace(/^#/, ''));
  const s = emptyState();
  const preset = q.get('preset');
  if (preset && /^[a-z]+\/[\w-]+$/.test(preset)) s.preset = preset;
  for (const [key, raw] of q) {
    const v = num(raw);
    if (v === undefined) continue;
    const parts = key.split('.');
    if (parts.length === 1 && (PARAMS as readonly string[]).includes(key)) s.params[`*.${key}`] = v;
    else if (parts.length === 2 && parts[0] === 'gait' && (GAIT_KEYS as readonly string[]).includes(parts[1])) s.gait[parts[1]] = v;
    else if (parts.length === 2 && (PARAMS as readonly string[]).includes(parts[1])) {
      const target = parts[0] === 'all' ? '*' : parts[0];
      if ((TARGETS as readonly string[]).includes(target)) s.params[`${target}.${parts[1]}`] = v;
    }
  }
  const c = q.get('control');
  if (c === 'manual' || c === 'auto') s.control = c;
  const style = styleFromHash(q);
  if (style) s.style = style;
  const kind = q.get('terrain') as TerrainKind | null;
  if (kind && TERRAIN_KINDS.includes(kind)) {
    const t: TerrainChoice = { ...DEFAULT_TERRAIN, kind };
    for (const k of ['slope', 'rise', 'run', 'count', 'left', 'right', 'seed'] as const) {
      const v = num(q.get(k));
      if (v !== undefined) t[k] = v;
    }
    s.terrain = t;
  }
  const speed = num(q.get('speed'));
  if (speed !== undefined) s.speed = Math.min(4, Math.max(0.1, speed));
  const look = q.get('look');
  if (look === 'wire' || look === 'filled') s.look = look;
  if (q.get('strobe') === '1') s.strobe = true;
  const dt = num(q.get('dt'));
  if (dt !== undefined) s.strobeDt = Math.min(2, Math.max(0.02, dt));
  const crowd = num(q.get('crowd'));
  if (crowd !== undefined) s.crowd = Math.min(MAX_CROWD, Math.max(1, Math.round(crowd)));
  return s;
}

/**
 * The `key=value` pairs of a hash that `decodeHash` did not take (unknown keys, values that are
 * not numbers or not one of the choices, malformed preset names), for telling the user. Pure.
 */
export function ignoredKeys(hash: string): string[] {
  const out: string[] = [];
  const q = new URLSearchParams(hash.replace(/^#/, ''));
  for (const [key, raw] of q) {
    const pair = new URLSearchParams([[key, raw]]).toString();
    const alone = decodeHash(`#${pair}`);
    const taken = ['slope', 'rise', 'run', 'count', 'left', 'right', 'seed', 'workers'].includes(key) || (key.startsWith('style.') && q.has('style')) ? num(raw) !== undefined : JSON.stringify(alone) !== JSON.stringify(emptyState());
    if (!taken) out.push(`${key}=${raw}`);
  }
  return out;
}
