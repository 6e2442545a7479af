// Canvas drawing: metre grid, terrain, the character (wireframe or filled), strobe ghosts,
// foot contacts, a crowd, and a network's joints. It only draws numbers the core computed.

import { strokeCrowd, type PoseRun, type ScreenMap } from './crowd-draw';

export type Look = 'wire' | 'filled';

/** Walkers per lane above which a crowd is drawn translucent, and walkers per stroke then. */
const DENSE = 40, STROKE = 24;

/** Offsets of the body points (x at the offset, y after it) and the contact flags within a pose. */
export interface PoseOffsets {
  hip: number;
  kneeL: number;
  kneeR: number;
  toeL: number;
  toeR: number;
  neck: number;
  head: number;
  elbL: number;
  elbR: number;
  handL: number;
  handR: number;
  contactL: number;
  contactR: number;
  heelL: number;
  heelR: number;
  ankleL: number;
  ankleR: number;
}

/**
 * Whether a pose has a foot to draw on one side: its heel and toe are apart (with point feet
 * the core gives heel = ankle = toe, and only the shank is drawn). Pure.
 */
export function hasFoot(p: ArrayLike<number>, o: number, heel: number, toe: number): boolean {
  return Math.hypot(p[o + heel] - p[o + toe], p[o + heel + 1] - p[o + toe + 1]) > 1e-6;
}

/**
 * The segments of one leg as pairs of point offsets: hip–knee, knee–ankle, and with a foot
 * the triangle ankle–heel–toe. Pure.
 */
export function legSegments(p: ArrayLike<number>, o: number, q: PoseOffsets, side: 'l' | 'r'): [number, number][] {
  const [knee, ankle, heel, toe] = side === 'l' ? [q.kneeL, q.ankleL, q.heelL, q.toeL] : [q.kneeR, q.ankleR, q.heelR, q.toeR];
  const segs: [number, number][] = [[q.hip, knee], [knee, ankle]];
  if (hasFoot(p, o, heel, toe)) segs.push([ankle, heel], [heel, toe], [toe, ankle]);
  return segs;
}

/** The offsets of the core's pose (`Layout.pose`: its value names, from the wasm at startup). */
export function poseOffsets(names: readonly string[]): PoseOffsets {
  const at = (n: string): number => {
    const i = names.indexOf(n);
    if (i < 0) throw new Error(`the core's pose has no ${n} (pose: ${names.join(', ')})`);
    return i;
  };
  const pt = (p: string): number => {
    const i = at(`${p}_x`);
    if (names[i + 1] !== `${p}_y`) throw new Error(`the core's pose has no ${p}_y after ${p}_x`);
    return i;
  };
  return {
    hip: pt('hip'), kneeL: pt('knee_l'), kneeR: pt('knee_r'), toeL: pt('toe_l'), toeR: pt('toe_r'), neck: pt('neck'), head: pt('head'),
    elbL: pt('elbow_l'), elbR: pt('elbow_r'), handL: pt('hand_l'), handR: pt('hand_r'), contactL: at('contact_l'), contactR: at('contact_r'),
    heelL: pt('heel_l'), heelR: pt('heel_r'), ankleL: pt('ankle_l'), ankleR: pt('ankle_r'),
  };
}

export interface Camera {
  /** World point at the canvas centre, m. */
  x: number;
  y: number;
  /** Pixels per metre (CSS pixels). */
  scale: number;
}

export class Renderer {
  readonly canvas: HTMLCanvasElement;
  readonly ctx: CanvasRenderingContext2D;
  w = 0;
  h = 0;
  cam: Camera = { x: 0, y: 0.9, scale: 150 };
  /** Where the body points are in a pose (from the core's layout). */
  readonly pose: PoseOffsets;

  constructor(canvas: HTMLCanvasElement, pose: PoseOffsets) {
    this.canvas = canvas;
    this.pose = pose;
    const ctx = canvas.getContext('2d', { alpha: false });
    if (!ctx) throw new Error('no 2D canvas');
    this.ctx = ctx;
    this.resize();
  }

  /** Matches the backing store to the element's size and the device pixel ratio. */
  resize(): void {
    const r = this.canvas.getBoundingClientRect();
    const dpr = Math.min(2, globalThis.devicePixelRatio || 1);
    const w = Math.max(1, Math.round(r.width)), h = Math.max(1, Math.round(r.height));
    if (w !== this.w || h !== this.h || this.canvas.width !== Math.round(w * dpr)) {
      this.w = w;
      this.h = h;
      this.canvas.width = Math.round(w * dpr);
      this.canvas.height = Math.round(h * dpr);
    }
    this.ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  }

  sx(x: number): number {
    return (x - this.cam.x) * this.cam.scale + this.w / 2;
  }

  sy(y: number): number {
    return this.h * 0.55 - (y - this.cam.y) * this.cam.scale;
  }

  /** Eases the camera toward a point (display only: frame-rate independent). */
  follow(x: number, y: number, frameDt: number): void {
    const a = 1 - Math.exp(-frameDt * 4);
    this.cam.x += (x - this.cam.x) * a;
    this.cam.y += (y - this.cam.y) * a;
  }

  clear(): void {
    this.ctx.fillStyle = '#fbfbf8';
    this.ctx.fillRect(0, 0, this.w, this.h);
  }

  /** Grid lines every metre (labelled) and every 0.25 m (faint); `heights` false leaves out the height labels (crowd lanes). */
  grid(heights = true): void {
    const c = this.ctx, s = this.cam.scale;
    const x0 = this.cam.x - this.w / 2 / s, x1 = this.cam.x + this.w / 2 / s;
    const y0 = this.cam.y - (this.h * 0.45) / s, y1 = this.cam.y + (this.h * 0.55) / s;
    const minor = s > 60 ? 0.25 : 1;
    c.lineWidth = 1;
    c.beginPath();
    for (let x = Math.floor(x0 / minor) * minor; x <= x1; x += minor) {
      const X = Math.round(this.sx(x)) + 0.5;
      c.moveTo(X, 0);
      c.lineTo(X, this.h);
    }
    for (let y = Math.floor(y0 / minor) * minor; y <= y1; y += minor) {
      const Y = Math.round(this.sy(y)) + 0.5;
      c.moveTo(0, Y);
      c.lineTo(this.w, Y);
    }
    c.strokeStyle = '#eeeeea';
    c.stroke();
    c.beginPath();
    const step = s > 25 ? 1 : 5;
    for (let x = Math.floor(x0 / step) * step; x <= x1; x += step) {
      const X = Math.round(this.sx(x)) + 0.5;
      c.moveTo(X, 0);
      c.lineTo(X, this.h);
    }
    for (let y = Math.floor(y0 / step) * step; y <= y1; y += step) {
      const Y = Math.round(this.sy(y)) + 0.5;
      c.moveTo(0, Y);
      c.lineTo(this.w, Y);
    }
    c.strokeStyle = '#d8d8d0';
    c.stroke();
    c.fillStyle = '#999';
    c.font = '11px system-ui, sans-serif';
    for (let x = Math.floor(x0 / step) * step; x <= x1; x += step) c.fillText(`${x} m`, this.sx(x) + 3, this.h - 6);
    if (heights) for (let y = Math.floor(y0 / step) * step; y <= y1; y += step) c.fillText(`${y} m`, 4, this.sy(y) - 3);
  }

  /** A ground outline (x0, y0, x1, y1, …), level before its first and after its last point. */
  terrain(pts: Float64Array, fill: string, stroke: string, lift = 0): void {
    if (pts.length < 2) return;
    const c = this.ctx, s = this.cam.scale;
    const left = this.cam.x - this.w / 2 / s - 1, right = this.cam.x + this.w / 2 / s + 1;
    c.beginPath();
    c.moveTo(this.sx(Math.min(left, pts[0])), this.sy(pts[1]) - lift);
    for (let i = 0; i < pts.length; i += 2) {
      if (pts[i] > right && i > 0 && pts[i - 2] > right) break;
      c.lineTo(this.sx(pts[i]), this.sy(pts[i + 1]) - lift);
    }
    const last = pts.length - 2;
    c.lineTo(this.sx(Math.max(right, pts[last])), this.sy(pts[last + 1]) - lift);
    c.strokeStyle = stroke;
    c.lineWidth = 2;
    c.stroke();
    if (fill) {
      c.lineTo(this.w + 10, this.h + 10);
      c.lineTo(-10, this.h + 10);
      c.closePath();
      c.fillStyle = fill;
      c.fill();
    }
  }

  private seg(p: ArrayLike<number>, o: number, a: number, b: number, dy = 0): void {
    this.ctx.moveTo(this.sx(p[o + a]), this.sy(p[o + a + 1]) - dy);
    this.ctx.lineTo(this.sx(p[o + b]), this.sy(p[o + b + 1]) - dy);
  }

  /**
   * One figure from a pose (the core's layout, `Sim.pose`) at offset `o`. The right side is
   * drawn behind and lighter.
   */
  figure(p: ArrayLike<number>, o: number, look: Look, headR: number, color: string, arms: boolean, alpha = 1): void {
    const c = this.ctx, s = this.cam.scale;
    const { hip: HIP, neck: NECK, head: HEAD, elbL: ELB_L, elbR: ELB_R, handL: HAND_L, handR: HAND_R } = this.pose;
    c.globalAlpha = alpha;
    c.lineCap = 'round';
    c.lineJoin = 'round';
    const filled = look === 'filled';
    const side = (leg: 'l' | 'r', elb: number, hand: number, col: string, width: number) => {
      c.beginPath();
      for (const [a, b] of legSegments(p, o, this.pose, leg)) this.seg(p, o, a, b);
      if (arms) {
        this.seg(p, o, NECK, elb);
        this.seg(p, o, elb, hand);
      }
      c.strokeStyle = col;
      c.lineWidth = width;
      c.stroke();
    };
    const wide = filled ? Math.max(2, 0.09 * s) : 2;
    side('r', ELB_R, HAND_R, filled ? '#9db4c8' : lighten(color), wide);
    c.beginPath();
    this.seg(p, o, HIP, NECK);
    c.strokeStyle = filled ? '#4a6f8f' : color;
    c.lineWidth = filled ? Math.max(3, 0.14 * s) : 2;
    c.stroke();
    side('l', ELB_L, HAND_L, filled ? '#2f5577' : color, wide);
    c.beginPath();
    c.arc(this.sx(p[o + HEAD]), this.sy(p[o + HEAD + 1]), headR * s, 0, Math.PI * 2);
    if (filled) {
      c.fillStyle = '#e8c9a8';
      c.fill();
      c.strokeStyle = '#4a6f8f';
      c.lineWidth = 1.5;
      c.stroke();
    } else {
      c.strokeStyle = color;
      c.lineWidth = 2;
      c.stroke();
    }
    c.globalAlpha = 1;
  }

  /** Dots on the toes that are on the ground (the pose's contact flags), of a pose at offset `o`. */
  contacts(p: ArrayLike<number>, o: number): void {
    const c = this.ctx, q = this.pose;
    for (const [toe, flag] of [[q.toeL, q.contactL], [q.toeR, q.contactR]] as const) {
      if (p[o + flag] !== 1) continue;
      c.beginPath();
      c.arc(this.sx(p[o + toe]), this.sy(p[o + toe + 1]), 5, 0, Math.PI * 2);
      c.fillStyle = '#d9480f';
      c.fill();
    }
  }

  /** Touchdown marks on the ground. */
  marks(points: { x: number; y: number; foot: number }[]): void {
    const c = this.ctx;
    for (const m of points) {
      const X = this.sx(m.x), Y = this.sy(m.y);
      c.beginPath();
      c.moveTo(X - 4, Y + 6);
      c.lineTo(X, Y);
      c.lineTo(X + 4, Y + 6);
      c.closePath();
      c.fillStyle = m.foot === 0 ? '#2f5577' : '#9db4c8';
      c.fill();
    }
  }

  /**
   * A crowd: the walkers of `runs` (walkers 0..n in order, `len` pose values each), the walkers
   * of lane b (`starts[b] .. starts[b + 1]`) lifted by b·laneDy m and stroked in `colors[b]`, one
   * path per lane (crowd-draw.ts). Small crowds seen close up also get heels and an arm. Returns
   * the walkers drawn (those in view).
   */
  crowdFigures(runs: readonly PoseRun[], n: number, len: number, laneDy: number, colors: readonly string[], starts: readonly number[]): number {
    const c = this.ctx, s = this.cam.scale;
    const detail = n <= 150 && s >= 60;
    const m: ScreenMap = { cx: this.cam.x, cy: this.cam.y, scale: s, ox: this.w / 2, oy: this.h * 0.55, left: this.cam.x - this.w / 2 / s - 1.5, right: this.cam.x + this.w / 2 / s + 1.5 };
    // A lane of more than DENSE walkers is drawn translucent (the more walkers, the fainter),
    // STROKE walkers a stroke, so that where they overlap the colour deepens (and the walkers at
    // its edges show one by one).
    const perLane = n / colors.length, dense = perLane > DENSE;
    c.lineCap = 'round';
    c.lineJoin = 'round';
    c.lineWidth = detail ? 1.6 : 1;
    c.globalAlpha = dense ? Math.min(1, 3 / Math.sqrt(perLane)) : 1;
    const drawn = strokeCrowd(c, runs, len, this.pose, m, starts, (b) => b * laneDy, colors, detail, dense ? STROKE : Infinity);
    c.globalAlpha = 1;
    return drawn;
  }

  /** A network scenario: each PG's joint angle θ as a pendulum, θ_out as a faint one. */
  network(names: string[], theta: number[], out: number[]): void {
    const c = this.ctx;
    const n = names.length, gap = this.w / (n + 1), L = Math.min(this.h * 0.35, gap * 0.45);
    c.font = '13px system-ui, sans-serif';
    c.lineCap = 'round';
    for (let i = 0; i < n; i++) {
      const X = gap * (i + 1), Y = this.h * 0.3;
      const tip = (a: number) => [X + L * Math.sin(a), Y + L * Math.cos(a)];
      const [ox, oy] = tip(out[i]);
      c.beginPath();
      c.moveTo(X, Y);
      c.lineTo(ox, oy);
      c.strokeStyle = '#c9d6e3';
      c.lineWidth = 3;
      c.stroke();
      const [tx, ty] = tip(theta[i]);
      c.beginPath();
      c.moveTo(X, Y);
      c.lineTo(tx, ty);
      c.strokeStyle = '#2f5577';
      c.lineWidth = 5;
      c.stroke();
      c.beginPath();
      c.arc(tx, ty, 8, 0, Math.PI * 2);
      c.fillStyle = '#2f5577';
      c.fill();
      c.fillStyle = '#333';
      c.fillText(`${names[i]}  θ = ${theta[i].toFixed(3)} rad`, X - L * 0.8, Y - 16);
    }
  }
}

/** The paper's strobe colours: blue (old) to red (new). */
export function strobeColor(f: number): string {
  return `hsl(${Math.round(240 * (1 - f))} 75% 45%)`;
}

function lighten(color: string): string {
  return color.startsWith('#') ? color + '88' : color;
}
