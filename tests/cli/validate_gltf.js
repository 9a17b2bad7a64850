// Validates a glTF file with the Khronos glTF Validator (npm: gltf-validator): prints its error and warning
// messages and the counts, exits 0 without errors, 1 with, 3 when the validator is not installed.
const fs = require('fs');
const path = require('path');
let validator;
try {
  validator = require('gltf-validator');
} catch (e) {
  console.log('gltf-validator is not installed (npm install -g gltf-validator)');
  process.exit(3);
}
const file = process.argv[2];
validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {
  uri: path.basename(file),
  externalResourceFunction: (uri) => Promise.reject(new Error('external resource ' + uri)),
}).then((report) => {
  for (const m of report.issues.messages)
    if (m.severity <= 1) console.log((m.severity === 0 ? 'error ' : 'warning ') + m.code + ' ' + m.pointer + ': ' + m.message);
  console.log('errors ' + report.issues.numErrors + ', warnings ' + report.issues.numWarnings);
  process.exit(report.issues.numErrors === 0 ? 0 : 1);
}).catch((e) => {
  console.log('validator failed: ' + e);
  process.exit(1);
});
