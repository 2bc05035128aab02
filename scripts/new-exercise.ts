/**
 * `npm run new-exercise -- <id> [--kind quaternion|vector|number|choice|explain|orientation] [--dir <folder>]`
 *
 * Writes exercises/<folder>/<id>.md from a commented template that already passes the checks,
 * then checks it. Refuses to overwrite a file, or to reuse an id that another file has.
 */
import { existsSync, mkdirSync, writeFileSync } from 'node:fs';
import { join, relative, resolve } from 'node:path';
import { discoverExercises, EXERCISES_DIR, loadExerciseFile, REPO_ROOT } from '../build/exercises/discover';
import { ID_PATTERN, KINDS } from '../build/exercises/schema';
import { selfTest } from '../build/exercises/self-test';
import { exerciseTemplate, type TemplateKind } from '../build/exercises/template';

function fail(message: string): never {
  console.error(`new-exercise: ${message}`);
  process.exit(1);
}

const args = process.argv.slice(2);
const option = (name: string): string | undefined => {
  const at = args.indexOf(`--${name}`);
  if (at < 0) return undefined;
  const value = args[at + 1];
  if (value === undefined || value.startsWith('--')) fail(`--${name} needs a value`);
  args.splice(at, 2);
  return value;
};
const kind = (option('kind') ?? 'quaternion') as TemplateKind;
const folder = option('dir') ?? '';
const [id, ...extra] = args;

if (!id) fail('give the id of the new exercise, e.g.  npm run new-exercise -- left-60  (options: --kind vector, --dir slide-59)');
if (extra.length) fail(`unexpected arguments: ${extra.join(' ')}`);
if (!ID_PATTERN.test(id)) fail(`"${id}" is not a valid id: use lower-case letters, digits and dashes, starting with a letter or digit (like left-60)`);
if (!(KINDS as readonly string[]).includes(kind)) fail(`--kind must be one of ${KINDS.join(', ')}, got "${kind}"`);
const dir = resolve(EXERCISES_DIR, folder);
if (relative(EXERCISES_DIR, dir).startsWith('..')) fail(`--dir must be a folder inside exercises/, got "${folder}"`);

const path = join(dir, `${id}.md`);
const shown = relative(REPO_ROOT, path);
if (existsSync(path)) fail(`${shown} already exists; it was left unchanged (pick another id, or edit that file)`);
const clash = discoverExercises([EXERCISES_DIR]).find((e) => e.id === id);
if (clash) fail(`the id "${id}" is already used by ${clash.file}; ids are routes (#/exercise/${id}), so they must be unique`);

mkdirSync(dir, { recursive: true });
writeFileSync(path, exerciseTemplate(id, kind), { flag: 'wx' });

const result = await selfTest(loadExerciseFile(path));
if (!result.ok) fail(`wrote ${shown}, but it does not pass the checks (please report this):\n  ${result.failures.join('\n  ')}`);
console.log(`Wrote ${shown} (a ${kind} exercise); it passes the checks.
Next: edit it, run  npm run check-exercises -- ${id}  and open #/exercise/${id} in  npm start.
The guide to every field is exercises/README.md.`);
