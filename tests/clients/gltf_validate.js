// Runs the Khronos glTF validator (npm gltf-validator) on every file named and prints its
// findings: every error and warning with its code, message and JSON pointer, the counts of
// infos and hints. Exit 0 when no file has an error, 1 when one has, 2 on a usage error or an
// unreadable file, 77 when the validator package is not installed (ctest: skipped).
//
//   node gltf_validate.js --modules DIR FILE.glb|FILE.gltf ...
//
// DIR holds node_modules/gltf-validator (scripts/setup.sh installs it under /opt/puppet/npm).
// External resources are read beside the file; puppet's writer embeds its buffer, so a
// request for one is reported (it would be a finding of its own).
'use strict';
const fs = require('fs');
const path = require('path');

const SEVERITY = ['error', 'warning', 'info', 'hint'];

function usage(message) {
  process.stderr.write(`gltf_validate: ${message}\n` +
                       'usage: node gltf_validate.js --modules DIR FILE...\n');
  process.exit(2);
}

function parseArgs(argv) {
  const files = [];
  let modules = null;
  for (let i = 0; i < argv.length; ++i) {
    if (argv[i] === '--modules') {
      if (i + 1 >= argv.length) usage('--modules needs a folder');
      modules = argv[++i];
    } else {
      files.push(argv[i]);
    }
  }
  if (!modules) usage('--modules DIR is required');
  if (files.length === 0) usage('no file to validate');
  return {modules, files};
}

function loadValidator(modules) {
  const where = path.join(modules, 'node_modules', 'gltf-validator');
  if (!fs.existsSync(path.join(where, 'package.json'))) {
    console.log(`skipped: the glTF validator is not installed (no ${where}); ` +
                'scripts/setup.sh --clients installs it');
    process.exit(77);
  }
  return require(where);
}

async function validateOne(validator, file) {
  let bytes;
  try {
    bytes = fs.readFileSync(file);
  } catch (e) {
    console.log(`${file}: cannot read: ${e.message}`);
    return {readable: false};
  }
  const external = [];
  const report = await validator.validateBytes(new Uint8Array(bytes), {
    uri: path.basename(file),
    maxIssues: 0,  // 0: no limit, every finding is printed
    externalResourceFunction: (uri) => {
      external.push(uri);
      return new Promise((resolve, reject) => {
        fs.readFile(path.join(path.dirname(file), decodeURIComponent(uri)),
                    (err, data) => (err ? reject(err.toString()) : resolve(new Uint8Array(data))));
      });
    },
  });
  const issues = report.issues;
  console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
              `${issues.numInfos} infos, ${issues.numHints} hints ` +
              `(validator ${report.validatorVersion}; ${report.info ? report.info.version : '?'}, ` +
              `${report.info ? report.info.animationCount : '?'} animations)`);
  for (const m of issues.messages) {
    const where = m.pointer !== undefined ? m.pointer : (m.offset !== undefined ? `byte ${m.offset}` : '');
    console.log(`  ${SEVERITY[m.severity] || m.severity} ${m.code} ${where}: ${m.message}`);
  }
  for (const uri of external) console.log(`  note: read the external resource '${uri}'`);
  return {readable: true, errors: issues.numErrors, warnings: issues.numWarnings};
}

async function main() {
  const {modules, files} = parseArgs(process.argv.slice(2));
  const validator = loadValidator(modules);
  let errors = 0, warnings = 0, unreadable = 0;
  for (const file of files) {
    const r = await validateOne(validator, file);
    if (!r.readable) {
      ++unreadable;
      continue;
    }
    errors += r.errors;
    warnings += r.warnings;
  }
  console.log(`gltf_validate: ${files.length} files, ${errors} errors, ${warnings} warnings` +
              (unreadable ? `, ${unreadable} unreadable` : ''));
  process.exit(unreadable ? 2 : errors ? 1 : 0);
}

main().catch((e) => {
  console.log(`gltf_validate: the validator failed: ${e && e.stack ? e.stack : e}`);
  process.exit(2);
});
