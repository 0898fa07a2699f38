#!/usr/bin/env node
// Validates a binary glTF file with the Khronos glTF validator.
// Usage: node validate.js FILE.glb
// Prints the numbers of errors, warnings, infos and hints and every message;
// exits 1 when there is any error (or the file cannot be read), else 0.
'use strict';

const fs = require('fs');
const path = require('path');
const validator = require('gltf-validator');

const SEVERITY = ['error', 'warning', 'info', 'hint'];

async function main() {
  const file = process.argv[2];
  if (!file || process.argv.length > 3) {
    console.error('usage: node validate.js FILE.glb');
    return 2;
  }
  let buf;
  try {
    buf = fs.readFileSync(file);
  } catch (e) {
    console.error(`${file}: cannot read: ${e.message}`);
    return 1;
  }
  const report = await validator.validateBytes(new Uint8Array(buf), {
    uri: path.basename(file),
    maxIssues: 0, // report them all
  });
  const issues = report.issues;
  console.log(`${file}: validator ${report.validatorVersion}`);
  console.log(
    `errors: ${issues.numErrors}, warnings: ${issues.numWarnings}, ` +
      `infos: ${issues.numInfos}, hints: ${issues.numHints}`,
  );
  for (const m of issues.messages) {
    const where = m.pointer ? ` at ${m.pointer}` : m.offset !== undefined ? ` at byte ${m.offset}` : '';
    console.log(`  ${SEVERITY[m.severity] || m.severity}: ${m.code}${where}: ${m.message}`);
  }
  if (report.info) {
    const i = report.info;
    console.log(
      `asset: glTF ${i.version}, generator ${JSON.stringify(i.generator)}, ` +
        `materials ${i.materialCount || 0}, animations ${i.animationCount || 0}, ` +
        `draw calls ${i.drawCallCount || 0}, vertices ${i.totalVertexCount || 0}, ` +
        `triangles ${i.totalTriangleCount || 0}`,
    );
  }
  return issues.numErrors > 0 ? 1 : 0;
}

main().then(
  (code) => process.exit(code),
  (e) => {
    console.error(`validation failed: ${e && e.message ? e.message : e}`);
    process.exit(1);
  },
);
