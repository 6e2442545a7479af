// Every scenario of scenarios/paper, scenarios/terrain and scenarios/styles, bundled at build time from the same
// TOML files the command line runs.

const files = import.meta.glob('../../scenarios/{paper,terrain,styles}/*.toml', { query: '?raw', import: 'default', eager: true }) as Record<string, string>;

export interface Preset {
  /** `paper/fig08_flat_arms` */
  id: string;
  /** The file's `name`. */
  name: string;
  toml: string;
}

export const PRESETS: Preset[] = Object.entries(files)
  .map(([path, toml]) => {
    const id = path.replace(/^.*scenarios\//, '').replace(/\.toml$/, '');
    const name = /^name\s*=\s*"([^"]*)"/m.exec(toml)?.[1] ?? id;
    return { id, name, toml };
  })
  .sort((a, b) => a.id.localeCompare(b.id));

export const DEFAULT_PRESET = 'paper/fig08_flat_arms';

export function preset(id: string): Preset | undefined {
  return PRESETS.find((p) => p.id === id);
}
