// Shared by the end-to-end test files: one chromium, pages opened on the built viewer, the page's
// test hook (`window.cpgwalk`) and problems (console errors, page errors) collected per page.

import { afterAll, beforeAll } from 'vitest';
import type { Page } from 'playwright-core';
import type { Server } from 'node:http';
import { launch, serve } from './harness';

export type State = {
  t: number;
  steps: number;
  walker: boolean;
  row: Record<string, number>;
  stats: { steps: number; stepLength: number; cadence: number; speed: number };
  phase: number;
  fault: string;
  paused: boolean;
  speed: number;
  look: string;
  strobe: boolean;
  crowd: number;
  crowdSteps: number;
  preset: string;
  auto: boolean;
  exact: boolean;
  pushes: number;
  terrain: string;
  hud: string;
  error: string;
};

export interface Pages {
  open(hash?: string, viewport?: { width: number; height: number }): Promise<Page>;
  /** Problems of every page so far (console errors and warnings, page errors). */
  problems: string[];
}

/** Starts the server and the browser for a test file (closed after it). */
export function pages(): Pages {
  let server: Server;
  let url = '';
  let close: () => Promise<void> = async () => undefined;
  let b: Awaited<ReturnType<typeof launch>>;
  const problems: string[] = [];
  beforeAll(async () => {
    ({ server, url } = await serve());
    b = await launch();
    close = b.close;
  });
  afterAll(async () => {
    await close();
    server?.close();
  });
  return {
    problems,
    async open(hash = '', viewport) {
      const page = await b.context.newPage();
      if (viewport) await page.setViewportSize(viewport);
      const where = () => `${hash || '(no hash)'}${viewport ? ` at ${viewport.width}x${viewport.height}` : ''}`;
      page.on('console', (m) => {
        if (m.type() === 'error' || m.type() === 'warning') problems.push(`${where()}: ${m.type()}: ${m.text()}`);
      });
      page.on('pageerror', (e) => problems.push(`${where()}: pageerror: ${e.message}`));
      await page.goto(url + hash);
      await page.waitForFunction(() => (window as any).cpgwalk?.ready === true, null, { timeout: 30_000 });
      return page;
    },
  };
}

export const state = (p: Page): Promise<State> => p.evaluate(() => (window as any).cpgwalk.state());
export const advance = (p: Page, n: number) => p.evaluate((k) => (window as any).cpgwalk.advance(k), n);
export const pause = (p: Page) => p.evaluate(() => (window as any).cpgwalk.pause(true));
/** Draws frames without stepping (the HUD and the camera update as on display frames). */
export const drawFrames = (p: Page, n = 1, dt = 1 / 60) => p.evaluate(([k, d]) => (window as any).cpgwalk.drawFrames(k, d), [n, dt] as const);
export const hash = (p: Page) => p.evaluate(() => location.hash);
export const blur = (p: Page) => p.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());

/** Sets a range input as a person dragging it would (an input event per change). */
export async function slide(p: Page, id: string, value: number): Promise<void> {
  await p.evaluate(([i, v]) => {
    const el = document.getElementById(i as string) as HTMLInputElement;
    el.value = String(v);
    el.dispatchEvent(new Event('input', { bubbles: true }));
  }, [id, value] as const);
}

/** A PG parameter's value in the core (any scenario, by PG name). */
export const pgValue = (p: Page, pg: string, param: string): Promise<number> => p.evaluate(([g, k]) => (window as any).cpgwalk.app.sim.get(g, k), [pg, param] as const);
