// Keyboard shortcuts (listed in the side panel's Keys section and the README).

import type { App } from './app';
import { pushButton } from './controls';

export function key(app: App, e: KeyboardEvent): void {
  const t = e.target as HTMLElement;
  if (t && (t.tagName === 'INPUT' && (t as HTMLInputElement).type !== 'range' && (t as HTMLInputElement).type !== 'checkbox')) return;
  if (t && (t.tagName === 'SELECT' || t.tagName === 'TEXTAREA')) return;
  const k = e.key;
  const act: Record<string, () => void> = {
    ' ': () => app.togglePause(),
    ArrowRight: () => nudge(app, 'c', 0.05),
    ArrowLeft: () => nudge(app, 'c', -0.05),
    ArrowUp: () => nudge(app, 'k', 0.5),
    ArrowDown: () => nudge(app, 'k', -0.5),
    '.': () => app.singleStep(),
    r: () => app.reset(),
    p: () => pushButton(app, 1),
    s: () => {
      app.strobe = !app.strobe;
      app.syncControls();
      app.updateHash();
    },
    w: () => {
      app.look = app.look === 'wire' ? 'filled' : 'wire';
      app.syncControls();
      app.updateHash();
    },
    ']': () => app.setSpeed(app.speed * 2),
    '[': () => app.setSpeed(app.speed / 2),
  };
  const f = act[k];
  if (f) {
    e.preventDefault();
    f();
  }
}

export function nudge(app: App, key: 'c' | 'k', delta: number): void {
  if (app.crowd) return;
  const v = app.sim.get('LH', key) + delta;
  app.set('*', key, Math.round(v * 1000) / 1000);
}
