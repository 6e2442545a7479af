// Keyboard shortcuts (listed in the side panel's Keys section and docs/viewer.md), acting
// through KeyActions only. A focused control keeps the keys it uses itself: a slider its
// arrows, a checkbox, radio button or button its space, a list or a text field all keys.

import type { KeyActions } from './actions';

/** Whether a key pressed on `target` belongs to that control rather than to the shortcuts. Pure (reads tag and type). */
export function keyBelongsToControl(target: { tagName?: string; type?: string; isContentEditable?: boolean } | null, key: string): boolean {
  if (!target || !target.tagName) return false;
  const tag = target.tagName.toUpperCase();
  if (tag === 'SELECT' || tag === 'TEXTAREA' || target.isContentEditable) return true;
  const arrows = key.startsWith('Arrow') || key === 'Home' || key === 'End' || key === 'PageUp' || key === 'PageDown';
  if (tag === 'INPUT') {
    const type = (target.type ?? 'text').toLowerCase();
    if (type === 'range') return arrows;
    if (type === 'checkbox' || type === 'radio') return key === ' ' || (type === 'radio' && arrows);
    return true; // text, number: typing
  }
  if (tag === 'BUTTON') return key === ' ' || key === 'Enter';
  return false;
}

export function shortcuts(a: KeyActions): Record<string, () => void> {
  return {
    ' ': () => a.togglePause(),
    ArrowRight: () => a.nudge('c', 0.05),
    ArrowLeft: () => a.nudge('c', -0.05),
    ArrowUp: () => a.nudge('k', 0.5),
    ArrowDown: () => a.nudge('k', -0.5),
    '.': () => a.singleStep(),
    r: () => a.reset(),
    p: () => void a.pushFromPanel(1),
    s: () => a.toggleStrobe(),
    w: () => a.toggleLook(),
    ']': () => a.scaleSpeed(2),
    '[': () => a.scaleSpeed(0.5),
  };
}

export function key(a: KeyActions, e: KeyboardEvent): void {
  if (e.ctrlKey || e.metaKey || e.altKey) return;
  if (keyBelongsToControl(e.target as HTMLElement | null, e.key)) return;
  const f = shortcuts(a)[e.key];
  if (f) {
    e.preventDefault();
    f();
  }
}
