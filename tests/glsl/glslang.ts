/**
 * glslangValidator (Khronos' reference GLSL front end, Debian package glslang-tools) run from
 * Node, shared by the tests of tests/glsl (npm run test:glsl, which installs the tool first).
 * Only tests/glsl may import this: the unit suite (npm run test:unit) runs before the tool is
 * ensured, so it must not need glslangValidator.
 */
import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { BuiltShader, ShaderFileSet } from '../../src/gl/core/shaderLoader';
import { SHADER_FILES, translateShaderLog } from '../../src/gl/core/shaderLoader';

export const GLSLANG = process.env.GLSLANG_VALIDATOR ?? 'glslangValidator';

export function requireGlslang(): void {
  const probe = spawnSync(GLSLANG, ['--version'], { encoding: 'utf8' });
  if (probe.error || probe.status !== 0)
    throw new Error(`${GLSLANG} not found: install it with \`sudo apt-get install -y glslang-tools\` (or set GLSLANG_VALIDATOR)`);
}

export interface Checked {
  label: string;
  built: BuiltShader;
}

/**
 * Compile shaders in batches of one glslangValidator process; returns label -> log (errors only,
 * mapped to the original file:line of `files`). Each call writes into its own temporary folder,
 * removed afterwards, so test files running in parallel never share a path.
 */
export function compileAll(shaders: readonly Checked[], files: ShaderFileSet = SHADER_FILES): Map<string, string> {
  requireGlslang();
  const failures = new Map<string, string>();
  const workDir = mkdtempSync(join(tmpdir(), 'pbr-glslang-'));
  try {
    const BATCH = 100;
    for (let start = 0; start < shaders.length; start += BATCH) {
      const batch = shaders.slice(start, start + BATCH);
      const failedBefore = failures.size;
      const paths = batch.map((s, k) => {
        const path = join(workDir, `${start + k}.${s.built.stage === 'vertex' ? 'vert' : 'frag'}`);
        writeFileSync(path, s.built.code);
        return path;
      });
      const run = spawnSync(GLSLANG, paths, { encoding: 'utf8', maxBuffer: 64 << 20 });
      if (run.error) throw run.error;
      // Output: each file's path on its own line, followed by that file's messages.
      const logs = new Map<string, string[]>();
      let current: string | undefined;
      for (const line of `${run.stdout}\n${run.stderr}`.split('\n')) {
        if (paths.includes(line.trim())) current = line.trim();
        else if (current && line.trim()) logs.get(current)?.push(line) ?? logs.set(current, [line]);
      }
      batch.forEach((s, k) => {
        const log = (logs.get(paths[k]!) ?? []).join('\n');
        if (/ERROR:/.test(log)) failures.set(s.label, translateShaderLog(log, files));
      });
      // A non-zero exit must be explained by an error of this batch, not of an earlier one.
      if (run.status !== 0 && failures.size === failedBefore)
        throw new Error(`glslangValidator exited ${run.status} without a parsable error:\n${run.stdout}${run.stderr}`);
    }
  } finally {
    rmSync(workDir, { recursive: true, force: true });
  }
  return failures;
}

/** The failures of compileAll as one message: `--- label` then its log, per shader. */
export function report(failures: Map<string, string>): string {
  return [...failures].map(([label, log]) => `--- ${label}\n${log}`).join('\n');
}
