// The top bar: preset, pause / step / reset, speed, look, strobe, share, and the downloads.

import type { App } from './app';
import { button, el } from './dom';
import { PRESETS } from './presets';
import type { Look } from './render';
import { saveButtons } from './save';
import { emptyState } from './urlstate';

export function buildBar(app: App): void {
  const bar = document.getElementById('bar')!;
  const sel = el('select', { id: 'preset', title: 'Preset: every scenario of scenarios/paper and scenarios/terrain, the same files the command line runs' });
  for (const p of PRESETS) sel.append(el('option', { value: p.id, text: `${p.id} — ${p.name}` }));
  sel.addEventListener('change', () => {
    app.stopCrowd(false);
    app.state = emptyState();
    app.attempt(() => app.load(sel.value));
  });
  const speed = el('input', { id: 'speed', type: 'range', min: '0.1', max: '4', step: '0.1', value: '1', title: 'Simulation speed, 0.1× to 4× real time (shortcut [ and ]: halve, double)' });
  speed.addEventListener('input', () => app.setSpeed(Number(speed.value)));
  const look = el('select', { id: 'look', title: 'Look: the paper\'s wireframe or a filled figure (shortcut w)' }, el('option', { value: 'wire', text: 'wireframe' }), el('option', { value: 'filled', text: 'filled' }));
  look.addEventListener('change', () => {
    app.look = look.value as Look;
    app.updateHash();
  });
  const strobe = el('input', { id: 'strobe', type: 'checkbox', title: 'Strobe: ghost poses every 0.1 s, blue (old) to red (new), like the paper\'s figures (shortcut s)' });
  strobe.addEventListener('change', () => {
    app.strobe = strobe.checked;
    app.ghosts = [];
    app.updateHash();
  });
  const sdt = el('input', { id: 'strobe-dt', class: 'num', type: 'number', min: '0.02', max: '2', step: '0.05', value: String(app.strobeDt), title: 'Strobe interval Δt: time between ghost poses, s' });
  sdt.addEventListener('change', () => {
    const v = Number(sdt.value);
    if (Number.isFinite(v) && v >= 0.02 && v <= 2) app.strobeDt = v;
    sdt.value = String(app.strobeDt);
    app.ghosts = [];
    app.updateHash();
  });
  bar.append(
    el('h1', { text: 'cpgwalk' }),
    sel,
    button('Pause', 'Pause / run (shortcut space)', () => app.togglePause(), 'pause'),
    button('Step', 'Single step: advance one trajectory sample (5 ms at the presets\' 200 Hz; shortcut .)', () => app.singleStep(), 'step'),
    button('Reset', 'Restart the walk from its start (live parameter changes and pushes are dropped; terrain, gait and control stay; shortcut r)', () => app.reset(), 'reset'),
    el('label', { title: speed.title }, 'speed', speed, el('output', { id: 'speed-out', text: '1×' })),
    look,
    el('label', { title: strobe.title }, strobe, 'strobe'),
    el('label', { title: sdt.title }, 'Δt', sdt, 's'),
    button('Share', 'Copy a link whose #hash holds the preset, parameters, terrain and view', () => share(app), 'share'),
    ...saveButtons(app),
  );
}

export function share(app: App): void {
  app.updateHash();
  const url = location.href;
  navigator.clipboard?.writeText(url).catch(() => undefined);
  app.showError('');
  app.note = `link: ${url}`;
  app.noteUntil = performance.now() + 4000;
}
