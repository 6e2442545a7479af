// The BVH and glTF downloads (issue 5) beside "Save TOML" / "Save CSV". No export logic here:
// the session's scenario (the Save TOML text) goes to the core, which runs it again from its
// start and writes the file with cpgwalk-export (bindings/wasm/src/export.rs) — the bytes
// `cpgwalk run session.toml --bvh F --glb F --fps N [--in-place]` writes (tested under Node).

import type { AnimFormat, Core } from './wasm';
import { button, download, el } from './dom';

/** What an export needs from the app. */
export interface ExportSource {
  core: Core;
  /** The session as a scenario (what Save TOML downloads). */
  sessionToml(): string;
  /** Steps walked in the session so far. */
  sessionSteps(): number;
  /** Shows a message in the error bar ('' clears it). */
  showError(msg: string): void;
}

/** Frame rates offered in the viewer (the command line also takes 24 and 120). */
export const FPS_OFFERED = [30, 60] as const;

export interface Exporter {
  id: string;
  label: string;
  tip: string;
  file: string;
  type: string;
  format: AnimFormat;
}

export const EXPORTERS: Exporter[] = [
  {
    id: 'download-bvh',
    label: 'Download BVH',
    tip: 'Download this session as BVH motion capture (Blender, MotionBuilder, …): the saved session run again from its start by the core, exactly what `cpgwalk run session.toml --bvh session.bvh` writes',
    file: 'session.bvh',
    type: 'text/plain',
    format: 'bvh',
  },
  {
    id: 'download-glb',
    label: 'Download glTF',
    tip: 'Download this session as binary glTF 2.0 (.glb: skinned figure with one animation, for Blender, Unity, Godot, three.js): the saved session run again from its start, exactly what `cpgwalk run session.toml --glb session.glb` writes',
    file: 'session.glb',
    type: 'model/gltf-binary',
    format: 'glb',
  },
];

/** The frame-rate choice, the in-place switch and one button per exporter, for the top bar. */
export function exportControls(src: ExportSource): HTMLElement {
  const fps = el('select', { id: 'export-fps', title: 'Frame rate of the BVH / glTF animation (resampled from the 1 ms simulation; `cpgwalk run --fps`)' }, ...FPS_OFFERED.map((f) => el('option', { value: String(f), text: `${f} fps` })));
  const inPlace = el('input', { id: 'export-in-place', type: 'checkbox', title: 'In place: remove the forward travel of the root, so the figure walks on the spot (for game-engine locomotion; `cpgwalk run --in-place`)' });
  const slot = el('span', { id: 'export-slot' }, fps, el('label', { title: inPlace.title }, inPlace, 'in place'));
  for (const x of EXPORTERS) {
    slot.append(button(x.label, `${x.tip}, at the frame rate and "in place" choice beside it. Walkers only; a session marked "Not exact" (live gait, terrain or control changes) is exported as Save TOML replays it.`, () => {
      try {
        if (src.sessionSteps() === 0) throw new Error('the session is empty (nothing walked since the start or the last reset)');
        const bytes = src.core.animation(src.sessionToml(), x.format, Number(fps.value), inPlace.checked);
        src.showError('');
        download(x.file, bytes, x.type);
      } catch (err) {
        src.showError(`${x.label}: ${err instanceof Error ? err.message : String(err)}`);
      }
    }, x.id));
  }
  return slot;
}
