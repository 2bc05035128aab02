// Makes sure the end-to-end tests have a browser: finds one, or installs one, or says what to install.
import { spawnSync } from 'node:child_process';
import { findChromium } from './browser.mjs';

function run(cmd, args, timeoutMs) {
  console.log(`[ensure-browser] ${cmd} ${args.join(' ')}`);
  const result = spawnSync(cmd, args, { stdio: 'inherit', timeout: timeoutMs });
  return result.status === 0;
}

function report(found) {
  console.log(`[ensure-browser] using ${found.path} (from ${found.source})`);
}

let found = findChromium();
if (found) {
  report(found);
  process.exit(0);
}

console.log('[ensure-browser] no Chromium found; trying to install one');
// 1. Playwright's own installer, where the network allows its download.
run('npx', ['--no-install', 'playwright', 'install', 'chromium'], 180_000);
found = findChromium();
// 2. Debian's package, when we are root on a Debian-like system.
if (!found && process.getuid?.() === 0 && spawnSync('sh', ['-c', 'command -v apt-get']).status === 0) {
  run('apt-get', ['update', '-qq'], 300_000);
  run('apt-get', ['install', '-y', '-qq', 'chromium'], 600_000);
  found = findChromium();
}
if (found) {
  report(found);
  process.exit(0);
}
console.error(`
[ensure-browser] No Chromium is available for the end-to-end tests, and none could be installed.
Install one of these, then run the tests again:
  - Debian/Ubuntu:  sudo apt-get install -y chromium     (gives /usr/bin/chromium)
  - any system:     npx playwright install chromium
  - or point CHROMIUM_PATH at an existing Chromium or Chrome executable.
`);
process.exit(1);
