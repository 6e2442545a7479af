// The viewer's module structure (issue 15): no module but main.ts imports app.ts; the bar, the
// keys and the panel act through the narrow interfaces of actions.ts, never the App class.

import { expect, test } from 'vitest';
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';

const SRC = new URL('../../src', import.meta.url).pathname;
const files = readdirSync(SRC).filter((f) => f.endsWith('.ts'));

/** The module specifiers a file imports: static (`import … from`, `export … from`, side-effect) and dynamic. */
export function importsOf(text: string): string[] {
  const out: string[] = [];
  const re = /(?:^|\n)\s*(?:import|export)\s[^'"]*?from\s*['"]([^'"]+)['"]|(?:^|\n)\s*import\s*['"]([^'"]+)['"]|import\(\s*['"]([^'"]+)['"]\s*\)/g;
  for (const m of text.matchAll(re)) out.push(m[1] ?? m[2] ?? m[3]);
  return out;
}

test('the import reader finds static, type-only, multi-line, side-effect and dynamic imports', () => {
  const text = "import { a } from './x';\nimport type { App } from './app';\nimport {\n  b,\n  c,\n} from \"./y\";\nimport './style.css';\nconst m = await import('./z');\nexport { d } from './w';\n// from './not-an-import'\n";
  expect(importsOf(text)).toEqual(['./x', './app', './y', './style.css', './z', './w']);
});

test('no module but main.ts imports app.ts', () => {
  expect(files).toContain('app.ts');
  expect(files).toContain('main.ts');
  const importers = files.filter((f) => importsOf(readFileSync(join(SRC, f), 'utf8')).some((s) => /^\.\/app(\.ts)?$/.test(s)));
  expect(importers).toEqual(['main.ts']);
});

test('the bar, the keys, the panel, the HUD and the scene know only narrow interfaces (no App)', () => {
  for (const f of ['bar.ts', 'keys.ts', 'controls.ts', 'hud.ts', 'scene.ts', 'hash-sync.ts', 'crowd-mode.ts', 'save.ts', 'store.ts', 'sim-session.ts']) {
    const text = readFileSync(join(SRC, f), 'utf8');
    expect(text, f).not.toMatch(/\bApp\b/);
  }
});

test('the session and the store have no DOM', () => {
  for (const f of ['sim-session.ts', 'store.ts', 'trail.ts']) {
    const text = readFileSync(join(SRC, f), 'utf8').replace(/\/\*[\s\S]*?\*\//g, '').replace(/\/\/[^\n]*/g, '');
    expect(text, f).not.toMatch(/\b(document|window|HTMLElement|requestAnimationFrame|location)\b/);
  }
});
