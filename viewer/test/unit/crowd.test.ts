import { expect, test } from 'vitest';
import { workersFor } from '../../src/crowd-client';

test('a crowd gets a worker per 500 walkers, leaving a core to the page', () => {
  expect(workersFor(1, 8)).toBe(1);
  expect(workersFor(1000, 2)).toBe(1);
  expect(workersFor(1000, 8)).toBe(2);
  expect(workersFor(2000, 8)).toBe(4);
  expect(workersFor(2000, 1)).toBe(1);
});
