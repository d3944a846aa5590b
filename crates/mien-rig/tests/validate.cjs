// Runs the Khronos glTF-Validator on each file named on the command line and
// prints one JSON line per file: {"file", "errors", "warnings", "messages"}, the
// messages being the codes and pointers of the errors. Resolves the validator
// from NODE_PATH or from the folder given in MIEN_GLTF_VALIDATOR_DIR.
"use strict";
const fs = require("fs");
const path = require("path");

function loadValidator() {
  const dir = process.env.MIEN_GLTF_VALIDATOR_DIR;
  if (dir) {
    return require(path.resolve(dir, "node_modules", "gltf-validator"));
  }
  return require("gltf-validator");
}

async function main() {
  const validator = loadValidator();
  for (const file of process.argv.slice(2)) {
    const bytes = new Uint8Array(fs.readFileSync(file));
    const report = await validator.validateBytes(bytes, {
      uri: path.basename(file),
      maxIssues: 100,
      externalResourceFunction: (uri) =>
        new Promise((resolve, reject) => {
          fs.readFile(path.resolve(path.dirname(file), decodeURIComponent(uri)), (err, data) =>
            err ? reject(err.toString()) : resolve(new Uint8Array(data)),
          );
        }),
    });
    const messages = report.issues.messages
      .filter((m) => m.severity === 0)
      .map((m) => `${m.code} at ${m.pointer || "?"}: ${m.message}`);
    console.log(
      JSON.stringify({
        file,
        errors: report.issues.numErrors,
        warnings: report.issues.numWarnings,
        messages,
      }),
    );
  }
}

main().catch((e) => {
  console.error(String(e));
  process.exit(1);
});
