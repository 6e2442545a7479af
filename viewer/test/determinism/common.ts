// What the wasm-vs-native tests share: where the native CLI and the wasm build are.

import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { Core } from '../../src/wasm';

export const ROOT = new URL('../../..', import.meta.url).pathname;
export const CLI = process.env.CPGWALK ?? join(ROOT, 'target/release/cpgwalk');
export const WASM = process.env.CPGWALK_WASM ?? join(ROOT, 'viewer/public/cpgwalk.wasm');

/** The wasm core, from the build the viewer serves. */
export const loadCore = (): Promise<Core> => Core.load(readFileSync(WASM));
