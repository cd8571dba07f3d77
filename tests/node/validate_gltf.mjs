// Runs the Khronos glTF validator on each file given and prints its issues.
// Usage: node validate_gltf.mjs FILE.gltf...
// Exit status: 0 when no file has an error (warnings, infos and hints are printed but
// allowed: SHADELAB_fixed_function is unknown to the validator by design), 1 when any file
// has an error, 2 when the validator cannot run.
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { createRequire } from 'node:module';

const require = createRequire(import.meta.url);
let validator;
try {
  validator = require('gltf-validator');
} catch (e) {
  console.error('validate_gltf: the gltf-validator package is missing; run `npm install` in ' +
                'tests/node (or .ci/install-deps)');
  process.exit(2);
}

const files = process.argv.slice(2);
if (files.length === 0) {
  console.error('usage: node validate_gltf.mjs FILE.gltf...');
  process.exit(2);
}

const severityName = ['error', 'warning', 'info', 'hint'];
let failed = 0;
for (const file of files) {
  let bytes;
  try {
    bytes = new Uint8Array(await readFile(file));
  } catch (e) {
    console.error(`${file}: cannot read: ${e.message}`);
    failed++;
    continue;
  }
  let report;
  try {
    report = await validator.validateBytes(bytes, {
      uri: file,
      maxIssues: 0,
      writeTimestamp: false,
      // Buffers are data URIs, except `scene wrap --external-buffer`'s NAME.bin beside the file:
      // a plain file name in the file's own folder is read; any other reference is a defect.
      externalResourceFunction: (uri) =>
        /^[^/\\:%]+\.bin$/.test(uri)
          ? readFile(path.join(path.dirname(file), uri)).then((b) => new Uint8Array(b))
          : Promise.reject(`external resource '${uri}' refused: a scene names only a .bin beside it`),
    });
  } catch (e) {
    console.error(`${file}: the validator could not read it: ${e}`);
    failed++;
    continue;
  }
  const issues = report.issues;
  console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
              `${issues.numInfos} infos, ${issues.numHints} hints (validator ${report.validatorVersion})`);
  for (const m of issues.messages)
    console.log(`  ${severityName[m.severity] ?? m.severity} ${m.code} at ${m.pointer ?? ''}: ${m.message}`);
  if (issues.numErrors > 0) failed++;
}
if (failed > 0) {
  console.error(`validate_gltf: ${failed} of ${files.length} files have errors`);
  process.exit(1);
}
