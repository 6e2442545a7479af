// Prints one cargo-style line for a vitest JSON report, so `make test`'s total counts it:
//   test result: ok. N passed; F failed; S skipped (LABEL)
// A missing or unreadable report counts as one failure (the suite did not run).
import { readFileSync } from 'node:fs';

const [file, label] = process.argv.slice(2);
let passed = 0, failed = 1, skipped = 0;
try {
  const r = JSON.parse(readFileSync(file, 'utf8'));
  passed = r.numPassedTests;
  failed = r.numFailedTests + (r.success || r.numFailedTests > 0 ? 0 : 1);
  skipped = r.numPendingTests + (r.numTodoTests ?? 0);
} catch (e) {
  console.error(`${label}: no test report (${e.message})`);
}
console.log(`test result: ${failed ? 'FAILED' : 'ok'}. ${passed} passed; ${failed} failed; ${skipped} ignored; (${label})`);
process.exit(failed ? 1 : 0);
