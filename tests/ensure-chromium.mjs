// Makes sure a Chromium exists before the browser tests. Playwright's own browser download
// cannot work on this kind of machine, so we use Debian's package: installed here when we are
// root with apt-get, otherwise we stop with the one command the user must run.
import { existsSync } from 'node:fs';
import { execSync } from 'node:child_process';
import { chromiumPath, DEFAULT_CHROMIUM } from './chromium-path.mjs';

const path = chromiumPath();
if (existsSync(path)) process.exit(0);

if (process.env.CHROMIUM_PATH) {
  console.error(`CHROMIUM_PATH=${path} does not exist. Point it at a Chromium binary or unset it.`);
  process.exit(1);
}
const isRoot = typeof process.getuid === 'function' && process.getuid() === 0;
const hasApt = (() => { try { execSync('command -v apt-get', { stdio: 'ignore' }); return true; } catch { return false; } })();
if (isRoot && hasApt) {
  console.log('Chromium not found: installing Debian\'s chromium with apt-get ...');
  execSync('apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium', { stdio: 'inherit' });
  if (existsSync(DEFAULT_CHROMIUM)) process.exit(0);
}
console.error('No Chromium found for the browser tests. Install it with:\n\n  sudo apt-get install -y chromium\n\nor set CHROMIUM_PATH to a Chromium binary.');
process.exit(1);
