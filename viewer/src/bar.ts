// The top bar: preset, pause / step / reset, speed, look, strobe, share, and the downloads. It
// acts through ViewActions only and shows the view store (subscribed by main.ts: `sync`).

import type { ViewActions } from './actions';
import { button, el } from './dom';
import { PRESETS } from './presets';
import type { Look } from './render';
import type { View } from './store';

/**
 * The preset list: a pick with the mouse loads at once; moving through the list with the keys
 * only selects, and Enter (or leaving the list) loads — so ↓ on the focused list does not switch
 * the walk at every press.
 */
export function presetSelect(load: (id: string) => void, current: () => string): HTMLSelectElement {
  const sel = el('select', { id: 'preset', 'aria-label': 'Preset', title: 'Preset: every scenario of scenarios/paper, scenarios/terrain and scenarios/styles, the same files the command line runs (keys: ↑/↓ choose, Enter loads)' });
  for (const p of PRESETS) sel.append(el('option', { value: p.id, text: `${p.id} — ${p.name}` }));
  let byKey = false;
  const commit = () => {
    byKey = false;
    if (sel.value !== current()) load(sel.value);
  };
  sel.addEventListener('keydown', (e) => {
    if (e.key === 'Enter') commit();
    else if (e.key === 'Escape') {
      byKey = false;
      sel.value = current();
    } else if (e.key.startsWith('Arrow') || e.key === 'Home' || e.key === 'End' || e.key === 'PageUp' || e.key === 'PageDown' || e.key.length === 1) byKey = true;
  });
  sel.addEventListener('change', () => {
    if (!byKey) commit();
  });
  sel.addEventListener('blur', () => {
    if (byKey) commit();
  });
  return sel;
}

export class Bar {
  private pause!: HTMLButtonElement;
  private speed!: HTMLInputElement;
  private speedOut!: HTMLOutputElement;
  private look!: HTMLSelectElement;
  private strobe!: HTMLInputElement;
  private strobeDt!: HTMLInputElement;
  readonly preset: HTMLSelectElement;

  constructor(a: ViewActions, bar: HTMLElement, presetId: () => string, downloads: HTMLElement[]) {
    this.preset = presetSelect((id) => a.loadPreset(id), presetId);
    const speed = (this.speed = el('input', { id: 'speed', type: 'range', min: '0.1', max: '4', step: '0.1', value: '1', title: 'Simulation speed, 0.1× to 4× real time (shortcut [ and ]: halve, double)' }));
    speed.addEventListener('input', () => a.setSpeed(Number(speed.value)));
    this.speedOut = el('output', { id: 'speed-out', for: 'speed', text: '1×' });
    const look = (this.look = el('select', { id: 'look', title: 'Look: the paper\'s wireframe or a filled figure (shortcut w)' }, el('option', { value: 'wire', text: 'wireframe' }), el('option', { value: 'filled', text: 'filled' })));
    look.addEventListener('change', () => a.setLook(look.value as Look));
    const strobe = (this.strobe = el('input', { id: 'strobe', type: 'checkbox', title: 'Strobe: ghost poses every Δt, blue (old) to red (new), like the paper\'s figures (shortcut s)' }));
    strobe.addEventListener('change', () => a.setStrobe(strobe.checked));
    const sdt = (this.strobeDt = el('input', { id: 'strobe-dt', class: 'num', type: 'number', min: '0.02', max: '2', step: '0.05', value: '0.1', title: 'Strobe interval Δt: time between ghost poses, s' }));
    sdt.addEventListener('change', () => a.setStrobeDt(Number(sdt.value)));
    this.pause = button('Pause', 'Pause / run (shortcut space)', () => a.togglePause(), 'pause');
    bar.append(
      el('h1', { text: 'cpgwalk' }),
      this.preset,
      this.pause,
      button('Step', 'Single step: advance one trajectory sample (5 ms at the presets\' 200 Hz; shortcut .)', () => a.singleStep(), 'step'),
      button('Reset', 'Restart the walk from its start (live parameter changes and pushes are dropped; terrain, gait and control stay; shortcut r)', () => a.reset(), 'reset'),
      el('label', { title: speed.title }, 'speed', speed, this.speedOut),
      el('label', { title: look.title }, 'look', look),
      el('label', { title: strobe.title }, strobe, 'strobe'),
      el('label', { title: sdt.title }, 'Δt', sdt, 's'),
      button('Share', 'Copy a link whose #hash holds the preset, parameters, terrain and view', () => a.share(), 'share'),
      ...downloads,
    );
  }

  /** Shows the view store's values. */
  sync(v: Readonly<View>, presetId: string): void {
    this.pause.textContent = v.paused ? 'Run' : 'Pause';
    if (document.activeElement !== this.speed) this.speed.value = String(v.speed);
    this.speedOut.value = `${v.speed}×`;
    this.look.value = v.look;
    this.strobe.checked = v.strobe;
    this.strobeDt.value = String(v.strobeDt);
    if (document.activeElement !== this.preset) this.preset.value = presetId;
  }
}
