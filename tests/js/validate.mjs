// Validate one glTF file with the Khronos glTF-Validator (npm package gltf-validator) and
// print its report as JSON; exit 1 when it has errors. External resources are refused: the
// assets signtrans writes are self-contained.
import fs from 'node:fs';
import validator from 'gltf-validator';

const path = process.argv[2];
const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(path)), {
  uri: path,
  maxIssues: 1000,
  externalResourceFunction: (uri) => Promise.reject(new Error(`external resource ${uri}`)),
});
process.stdout.write(JSON.stringify(report, null, 1) + '\n');
process.exit(report.issues.numErrors > 0 ? 1 : 0);
