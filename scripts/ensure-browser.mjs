// Makes sure there is a browser: finds one, or installs one, or says what to install.
//   node scripts/ensure-browser.mjs          the end-to-end tests' browser: Chromium's headless shell
//                                            where it can be had, else a full Chromium
//   node scripts/ensure-browser.mjs --full   a full Chromium (the benchmarks and Lighthouse)
import { spawnSync } from 'node:child_process';
import { findChromium, findTestBrowser } from './browser.mjs';

const full = process.argv.includes('--full');
const find = full ? findChromium : findTestBrowser;

function run(cmd, args, timeoutMs) {
  console.log(`[ensure-browser] ${cmd} ${args.join(' ')}`);
  const result = spawnSync(cmd, args, { stdio: 'inherit', timeout: timeoutMs });
  return result.status === 0;
}

function done(found) {
  console.log(`[ensure-browser] using ${found.path} (from ${found.source})`);
  if (!full && !found.headlessShell) {
    console.log('[ensure-browser] no Chromium headless shell: the end-to-end tests run in the full browser, about 1.7× slower');
  }
  process.exit(0);
}

const canApt = process.getuid?.() === 0 && spawnSync('sh', ['-c', 'command -v apt-get']).status === 0;
let aptUpdated = false;
function aptInstall(pkg) {
  if (!aptUpdated) aptUpdated = run('apt-get', ['update', '-qq'], 300_000);
  return run('apt-get', ['install', '-y', '-qq', pkg], 600_000);
}

let found = find();
if (found && (full || found.headlessShell)) done(found);

// The tests' browser: a full Chromium works, but the headless shell is worth a package install.
if (!full && canApt) {
  console.log('[ensure-browser] installing Debian\'s chromium-headless-shell for the end-to-end tests');
  aptInstall('chromium-headless-shell');
  found = find();
}
if (found) done(found);

console.log('[ensure-browser] no Chromium found; trying to install one');
// 1. Playwright's own installer, where the network allows its download.
run('npx', ['--no-install', 'playwright', 'install', 'chromium'], 180_000);
found = find();
// 2. Debian's package, when we are root on a Debian-like system.
if (!found && canApt) {
  aptInstall('chromium');
  found = find();
}
if (found) done(found);
console.error(`
[ensure-browser] No Chromium is available${full ? '' : ' for the end-to-end tests'}, and none could be installed.
Install one of these, then run again:
  - Debian/Ubuntu:  sudo apt-get install -y ${full ? 'chromium' : 'chromium-headless-shell    (or chromium)'}
  - any system:     npx playwright install chromium
  - or point CHROMIUM_PATH at an existing Chromium or Chrome executable.
`);
process.exit(1);
