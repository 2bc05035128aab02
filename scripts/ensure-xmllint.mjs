// Makes sure `xmllint` (libxml2) is there for validating the SCORM manifest: finds it, or installs
// Debian's libxml2-utils when root, or says what to install (as ensure-browser.mjs does for Chromium).
import { spawnSync } from 'node:child_process';

const found = () => spawnSync('xmllint', ['--version'], { encoding: 'utf8' }).status === 0;

if (!found() && process.getuid?.() === 0 && spawnSync('sh', ['-c', 'command -v apt-get']).status === 0) {
  console.log('[ensure-xmllint] no xmllint; installing libxml2-utils');
  spawnSync('apt-get', ['update', '-qq'], { stdio: 'inherit', timeout: 300_000 });
  spawnSync('apt-get', ['install', '-y', '-qq', 'libxml2-utils'], { stdio: 'inherit', timeout: 300_000 });
}
if (!found()) {
  console.error(`[ensure-xmllint] xmllint is needed to validate the SCORM package and could not be installed.
  - Debian/Ubuntu:  sudo apt-get install -y libxml2-utils
  - macOS:          it comes with the system (xmllint --version)`);
  process.exit(1);
}
