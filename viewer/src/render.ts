// Canvas drawing: metre grid, terrain, the character (wireframe or filled), strobe ghosts,
// foot contacts, a crowd, and a network's joints. It only draws numbers the core computed.

export type Look = 'wire' | 'filled';

/** Body point offsets within a pose (x at o, y at o + 1), from the hip. */
const HIP = 0, KNEE_L = 2, KNEE_R = 4, TOE_L = 6, TOE_R = 8, NECK = 10, HEAD = 12, ELB_L = 14, ELB_R = 16, HAND_L = 18, HAND_R = 20;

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

  constructor(canvas: HTMLCanvasElement) {
    this.canvas = canvas;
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
   * One figure from a pose at offset `o` (hip x first; the row layout of trajectory.csv from
   * `hip_x`). `far` = the right side, drawn behind and lighter.
   */
  figure(p: ArrayLike<number>, o: number, look: Look, headR: number, color: string, arms: boolean, alpha = 1): void {
    const c = this.ctx, s = this.cam.scale;
    c.globalAlpha = alpha;
    c.lineCap = 'round';
    c.lineJoin = 'round';
    const filled = look === 'filled';
    const side = (knee: number, toe: number, elb: number, hand: number, col: string, width: number) => {
      c.beginPath();
      this.seg(p, o, HIP, knee);
      this.seg(p, o, knee, toe);
      if (arms) {
        this.seg(p, o, NECK, elb);
        this.seg(p, o, elb, hand);
      }
      c.strokeStyle = col;
      c.lineWidth = width;
      c.stroke();
    };
    const wide = filled ? Math.max(2, 0.09 * s) : 2;
    side(KNEE_R, TOE_R, ELB_R, HAND_R, filled ? '#9db4c8' : lighten(color), wide);
    c.beginPath();
    this.seg(p, o, HIP, NECK);
    c.strokeStyle = filled ? '#4a6f8f' : color;
    c.lineWidth = filled ? Math.max(3, 0.14 * s) : 2;
    c.stroke();
    side(KNEE_L, TOE_L, ELB_L, HAND_L, filled ? '#2f5577' : color, wide);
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

  /** Dots on the toes that are on the ground (contact flags at `ci`, `ci + 1`). */
  contacts(p: ArrayLike<number>, o: number, ci: number): void {
    const c = this.ctx;
    for (const [toe, k] of [[TOE_L, 0], [TOE_R, 1]] as const) {
      if (p[ci + k] !== 1) continue;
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
   * A crowd: `n` poses of `len` values (hip x first), walker `i` lifted by `laneY(i)` m (its
   * lane), coloured by bucket. Small figures are drawn as a few batched strokes (legs and torso)
   * per colour.
   */
  crowd(poses: Float32Array, n: number, len: number, laneY: (i: number) => number, bucketOf: (i: number) => number, colors: string[]): void {
    const c = this.ctx, s = this.cam.scale;
    const simple = n > 150 || s < 60;
    const left = this.cam.x - this.w / 2 / s - 1.5, right = this.cam.x + this.w / 2 / s + 1.5;
    c.lineCap = 'round';
    c.lineWidth = simple ? 1 : 1.6;
    for (let b = 0; b < colors.length; b++) {
      c.beginPath();
      for (let i = n - 1; i >= 0; i--) {
        if (bucketOf(i) !== b) continue;
        const o = i * len;
        const hx = poses[o];
        if (hx < left || hx > right) continue;
        const dy = laneY(i) * s;
        this.seg(poses, o, HIP, KNEE_L, dy);
        this.seg(poses, o, KNEE_L, TOE_L, dy);
        this.seg(poses, o, HIP, KNEE_R, dy);
        this.seg(poses, o, KNEE_R, TOE_R, dy);
        this.seg(poses, o, HIP, HEAD, dy);
        if (!simple) {
          this.seg(poses, o, NECK, ELB_L, dy);
          this.seg(poses, o, ELB_L, HAND_L, dy);
        }
      }
      c.strokeStyle = colors[b];
      c.stroke();
    }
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
