/**
 * `npm run package:scorm`: builds the site and writes the SCORM 1.2 package
 * (dist-scorm/rotations-lecture-scorm12.zip), its manifest validated against the SCORM 1.2 schemas.
 * Options: --from <dir> packages an existing build instead of building; --out <file> sets the zip.
 */
import { execFileSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { packageFiles, validateManifest, zipPackage } from './scorm/package.ts';
import pkg from '../package.json' with { type: 'json' };

const args = process.argv.slice(2);
const option = (name: string) => {
  const i = args.indexOf(`--${name}`);
  return i >= 0 ? args[i + 1] : undefined;
};
const out = resolve(option('out') ?? 'dist-scorm/rotations-lecture-scorm12.zip');
let siteDir = option('from');
let built: string | undefined;
if (!siteDir) {
  built = siteDir = mkdtempSync(join(tmpdir(), 'scorm-site-'));
  console.log('[package:scorm] building the site…');
  execFileSync('npx', ['vite', 'build', '--outDir', siteDir, '--emptyOutDir', '--logLevel', 'warn'], { stdio: 'inherit' });
}
try {
  const files = packageFiles(resolve(siteDir), {
    identifier: 'rotations-lecture',
    version: pkg.version,
    title: 'Representations of 3D rotations',
    itemTitle: 'Lecture (slides 40–74) and exercises',
  });
  const check = mkdtempSync(join(tmpdir(), 'scorm-manifest-'));
  writeFileSync(join(check, 'imsmanifest.xml'), files.get('imsmanifest.xml')!);
  validateManifest(join(check, 'imsmanifest.xml'));
  rmSync(check, { recursive: true, force: true });
  mkdirSync(dirname(out), { recursive: true });
  const zip = zipPackage(files);
  writeFileSync(out, zip);
  console.log(`[package:scorm] ${out}: ${files.size} files, ${(zip.length / 1024).toFixed(0)} KB; imsmanifest.xml validates against the SCORM 1.2 schemas`);
} finally {
  if (built) rmSync(built, { recursive: true, force: true });
}
