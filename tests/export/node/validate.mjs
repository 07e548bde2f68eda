// validate.mjs FILE...: run the Khronos glTF-Validator (npm gltf-validator) on each exported file.
// Passes only with 0 errors AND 0 warnings; infos and hints are printed but allowed.
// Exit 0 = all pass, 1 = some file has issues, 2 = a file could not be read or validated.
import fs from 'node:fs';
import path from 'node:path';
import validator from 'gltf-validator';

const files = process.argv.slice(2);
if (files.length === 0) {
  console.error('usage: node validate.mjs FILE.glb|FILE.gltf ...');
  process.exit(2);
}

let failed = false;
for (const file of files) {
  let bytes;
  try {
    bytes = new Uint8Array(fs.readFileSync(file));
  } catch (e) {
    console.error(`${file}: cannot read: ${e.message}`);
    process.exit(2);
  }
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 200,
    // Exports embed their buffer, so any external resource is itself a defect worth seeing.
    externalResourceFunction: (uri) =>
      Promise.reject(new Error(`unexpected external resource '${uri}'`)),
  });
  const i = report.issues;
  const info = report.info ?? {};
  console.log(`${file}: errors=${i.numErrors} warnings=${i.numWarnings} infos=${i.numInfos} ` +
              `hints=${i.numHints} (validator ${report.validatorVersion}; ` +
              `${info.totalVertexCount ?? '?'} vertices, ${info.drawCallCount ?? '?'} draw calls, ` +
              `${info.animationCount ?? 0} animations, morph targets: ${info.hasMorphTargets ?? false})`);
  for (const m of i.messages) {
    const severity = ['error', 'warning', 'info', 'hint'][m.severity] ?? m.severity;
    console.log(`  [${severity}] ${m.code} ${m.pointer ?? m.offset ?? ''}: ${m.message}`);
  }
  if (i.numErrors > 0 || i.numWarnings > 0 || i.truncated) failed = true;
}
process.exit(failed ? 1 : 0);
