// Makes sure the system tools the test suite needs exist, installing Debian's package when we
// are root with apt-get, otherwise stopping with the one command the user must run.
//   node tests/ensure-tools.mjs chromium glslang
// Playwright's own browser download cannot work on this kind of machine, so the browser is
// Debian's chromium; CHROMIUM_PATH overrides it.
import { existsSync } from 'node:fs';
import { execSync } from 'node:child_process';
import { chromiumPath, DEFAULT_CHROMIUM } from './chromium-path.mjs';

const TOOLS = {
  chromium: { path: () => chromiumPath(), installs: DEFAULT_CHROMIUM, pkg: 'chromium', override: 'CHROMIUM_PATH' },
  glslang: { path: () => '/usr/bin/glslangValidator', installs: '/usr/bin/glslangValidator', pkg: 'glslang-tools' },
};

const canApt = () => {
  const isRoot = typeof process.getuid === 'function' && process.getuid() === 0;
  try {
    execSync('command -v apt-get', { stdio: 'ignore' });
    return isRoot;
  } catch {
    return false;
  }
};

function ensure(name) {
  const tool = TOOLS[name];
  if (!tool) throw new Error(`unknown tool ${name}`);
  const path = tool.path();
  if (existsSync(path)) return true;
  if (tool.override && process.env[tool.override]) {
    console.error(`${tool.override}=${path} does not exist. Point it at the binary or unset it.`);
    return false;
  }
  if (canApt()) {
    console.log(`${name} not found: installing Debian's ${tool.pkg} with apt-get ...`);
    execSync(`apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq ${tool.pkg}`, { stdio: 'inherit' });
    if (existsSync(tool.installs)) return true;
  }
  console.error(`No ${name} found for the tests. Install it with:\n\n  sudo apt-get install -y ${tool.pkg}\n`);
  return false;
}

const names = process.argv.slice(2);
if (!names.every(ensure)) process.exit(1);
