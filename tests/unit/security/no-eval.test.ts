import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import { describe, expect, test } from 'vitest';

const ROOT = join(__dirname, '../../..');

function sourceFiles(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) return sourceFiles(path);
    return /\.(ts|js|mjs)$/.test(name) ? [path] : [];
  });
}

/** Lines that run strings as code, or put HTML into the page outside the one trusted sink. */
export function findUnsafeLines(text: string): string[] {
  const hits: string[] = [];
  text.split('\n').forEach((line, i) => {
    const code = line.replace(/\/\/.*$/, (c) => (c.includes('trusted-html') ? c : ''));
    if (/\beval\s*\(/.test(code)) hits.push(`${i + 1}: eval`);
    if (/\bnew\s+Function\s*\(/.test(code)) hits.push(`${i + 1}: new Function`);
    if (/\b(setTimeout|setInterval)\s*\(\s*['"`]/.test(code)) hits.push(`${i + 1}: string timer`);
    if (/\.(innerHTML|outerHTML)\s*[+]?=|insertAdjacentHTML\s*\(|document\.write\s*\(/.test(code) && !line.includes('// trusted-html'))
      hits.push(`${i + 1}: HTML sink`);
  });
  return hits;
}

describe('no code from strings, no unescaped HTML', () => {
  test('the checker itself catches each forbidden form', () => {
    expect(findUnsafeLines('eval("1")')).toHaveLength(1);
    expect(findUnsafeLines('const f = new Function("return 1")')).toHaveLength(1);
    expect(findUnsafeLines('el.innerHTML = userText')).toHaveLength(1);
    expect(findUnsafeLines('el.innerHTML += x')).toHaveLength(1);
    expect(findUnsafeLines('el.insertAdjacentHTML("beforeend", x)')).toHaveLength(1);
    expect(findUnsafeLines('setTimeout("alert(1)", 0)')).toHaveLength(1);
    expect(findUnsafeLines('el.innerHTML = html; // trusted-html')).toHaveLength(0);
    expect(findUnsafeLines('// we never call eval(x) here')).toHaveLength(0);
  });

  test('no src/ file uses eval, new Function or an HTML sink other than setTrustedHtml', () => {
    const offenders = sourceFiles(join(ROOT, 'src')).flatMap((file) =>
      findUnsafeLines(readFileSync(file, 'utf8')).map((hit) => `${relative(ROOT, file)}:${hit}`),
    );
    expect(offenders).toEqual([]);
  });

  test('the only trusted HTML sink is in src/ui/dom.ts', () => {
    const sinks = sourceFiles(join(ROOT, 'src')).filter((file) => /trusted-html/.test(readFileSync(file, 'utf8')));
    expect(sinks.map((f) => relative(ROOT, f))).toEqual(['src/ui/dom.ts']);
  });
});
