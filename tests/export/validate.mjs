// Validates .glb files with the Khronos glTF validator (npm `gltf-validator`).
// Usage: node validate.mjs FILE.glb...
// Prints one line per file with its error/warning/info counts and every issue's message;
// exits 1 if any file has an error or a warning (the README promises 0 of both; infos are
// printed, not fatal).
import { readFile } from 'node:fs/promises';
import validator from 'gltf-validator';

let failed = 0;
for (const path of process.argv.slice(2)) {
  const data = new Uint8Array(await readFile(path));
  const report = await validator.validateBytes(data, { maxIssues: 100, format: 'glb' });
  const { numErrors, numWarnings, numInfos } = report.issues;
  const ok = numErrors === 0 && numWarnings === 0 && report.info && report.info.animationCount === 1;
  console.log(`${ok ? 'ok' : 'FAIL'} ${path}: ${numErrors} errors, ${numWarnings} warnings, ${numInfos} infos; ` +
    `${report.info ? report.info.animationCount : 0} animation(s), ${report.info ? report.info.totalVertexCount : 0} vertices`);
  for (const m of report.issues.messages) {
    console.log(`  ${['error', 'warning', 'info', 'hint'][m.severity]} ${m.code} ${m.pointer || ''}: ${m.message}`);
  }
  if (!ok) failed++;
}
process.exit(failed ? 1 : 0);
