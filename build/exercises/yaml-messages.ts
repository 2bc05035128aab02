/**
 * Turns the YAML parser's errors for an exercise's front matter into ONE message for the author, at the
 * line that holds the mistake. The parser often reports a mis-indented or colon-less line at the line
 * before it, as a follow-on of the value above ("Nested mappings are not allowed in compact mappings",
 * "Implicit keys need to be on a single line"), and an unclosed quote at the end of the front matter; an
 * instructor needs "line 10: wrong indentation …" instead. The usual mistakes are recognized from the
 * text itself (tabs, a field indented more or less than its siblings, a missing colon, an unclosed
 * quote); anything else falls back to the parser's first message.
 */

/** The part of a YAML error these messages use (the `yaml` package's YAMLError). */
export interface YamlErrorLike {
  readonly message: string;
  readonly linePos?: readonly { line: number; col: number }[];
}

/** The text of a block-mapping key line: indentation, `- ` item markers, the key, and what follows the colon. */
const KEY = /^((?:-[ \t]+)*)([A-Za-z_][\w-]*|"[^"]*"|'[^']*')[ \t]*:(?:[ \t]+(.*))?$/;
/** A key line's value that opens a nested block (nothing, a comment, or a block scalar header). */
const OPENS_BLOCK = /^(?:#.*)?$|^[|>][-+0-9]*[ \t]*(?:#.*)?$/;

const plural = (n: number, word: string) => `${n} ${word}${n === 1 ? '' : 's'}`;

/**
 * One message for the front matter's YAML errors.
 * @param frontMatter the YAML text between the `---` lines
 * @param firstLine the file's line number of the front matter's first line
 * @param errors the parser's errors (at least one)
 */
export function yamlMessage(frontMatter: string, firstLine: number, errors: readonly YamlErrorLike[]): string {
  const lines = frontMatter.split('\n');
  const fileLine = (e: YamlErrorLike) => (e.linePos?.[0]?.line ?? 0) + firstLine - 1;

  const tabLines = lines.map((l, i) => (/^[ ]*\t/.test(l) ? i + firstLine : 0)).filter((n) => n > 0);
  if (tabLines.length && errors.some((e) => /tab/i.test(e.message))) {
    const others = tabLines.length > 1 ? ` (also on ${tabLines.length === 2 ? 'line' : 'lines'} ${tabLines.slice(1).join(', ')})` : '';
    return `line ${tabLines[0]}: wrong indentation: the line is indented with a tab character, and YAML indents with spaces only: replace the tabs with spaces${others}`;
  }

  const firstError = Math.min(...errors.map(fileLine).filter((n) => n >= firstLine), Number.MAX_SAFE_INTEGER);
  const { inside, unclosed: quote } = quotes(lines);
  if (quote && errors.some((e) => /missing closing/i.test(e.message)))
    return `line ${quote.line + firstLine}: the quote ${quote.char} opened here is never closed: end the text with ${quote.char} on the same line (or leave the quotes out)`;

  const layout = layoutProblem(lines, firstLine, inside);
  // Only a problem at (or just after) the place where the parser stumbled is the cause of its errors.
  if (layout && layout.line + firstLine <= firstError + 1) return `line ${layout.line + firstLine}: ${layout.text}`;

  const e = errors[0];
  const line = e.linePos?.[0]?.line;
  const reason = e.message.split('\n')[0].replace(/ at line \d+, column \d+:?$/, '');
  // The usual cause for instructors: a colon followed by a space inside unquoted text.
  const tip = /compact mappings|mapping values are not allowed|Implicit map keys/i.test(reason)
    ? ' (text that contains ": " must be put in quotes, or written on the next lines after "feedback: |")'
    : /flow|Unexpected scalar/i.test(reason) && frontMatter.includes('{{')
      ? ' (a value that starts with "{{" must be put in quotes, and lists of such values written as lines starting with "- ", not [ … ])'
      : /column|indent/i.test(reason)
        ? ' (wrong indentation: the fields of one block must start in the same column)'
        : '';
  return `${line ? `line ${line + firstLine - 1}: ` : ''}the front matter is not valid YAML: ${reason}${tip}`;
}

/**
 * Quoted values over several lines: the 0-based lines that continue one (not to be read as fields), and
 * the line whose quote is never closed, if any.
 */
function quotes(lines: readonly string[]): { inside: Set<number>; unclosed?: { line: number; char: string } } {
  const inside = new Set<number>();
  let open: { line: number; char: string } | undefined;
  lines.forEach((text, i) => {
    let rest = text;
    if (open) inside.add(i);
    else {
      const m = /^[ \t]*(?:-[ \t]+)*(?:[\w-]+[ \t]*:[ \t]+)?(["'])(.*)$/.exec(text);
      if (!m) return;
      open = { line: i, char: m[1] };
      rest = m[2];
    }
    const closing = open.char === '"' ? /(?:^|[^\\])(?:\\\\)*"/ : /(?:^|[^'])(?:'')*'(?!')/;
    if (closing.test(rest)) open = undefined;
  });
  return { inside, unclosed: open };
}

/**
 * A field indented more or less than its siblings, or a field without its colon: the first one, with
 * its 0-based line. Lines inside block scalars (`feedback: |`) and continuation lines are skipped.
 * @param base the file's line number of `lines[0]`, for the lines named in the text
 * @param quoted the lines that continue a quoted value
 */
function layoutProblem(lines: readonly string[], base: number, quoted: ReadonlySet<number>): { line: number; text: string } | undefined {
  type Key = { col: number; line: number; name: string };
  /** The open blocks: the column their keys start at, and the last key line seen in each. */
  const open: Key[] = [{ col: 0, line: -1, name: '' }];
  /** The last field line, and whether its value is a nested block (nothing after the colon). */
  let previous: (Key & { opens: boolean }) | undefined;
  let blockScalarAbove: number | undefined;
  const spaces = (k: Key) => `"${k.name}:" on line ${k.line + base} has ${plural(k.col, 'space')}`;
  for (let i = 0; i < lines.length; i++) {
    const text = lines[i];
    if (quoted.has(i) || /^\s*(?:#.*)?$/.test(text)) continue;
    const indent = /^ */.exec(text)![0].length;
    if (blockScalarAbove !== undefined) {
      if (indent > blockScalarAbove) continue;
      blockScalarAbove = undefined;
    }
    const body = text.slice(indent);
    const key = KEY.exec(body);
    if (!key) {
      // Not a field: a list item, a continuation of the value above, or a field without its colon.
      const word = /^([A-Za-z_][\w-]*)[ \t]+([^:#\s][^:]*)$/.exec(body);
      if (word && indent === open[open.length - 1].col && previous && (!previous.opens || indent > previous.col))
        return { line: i, text: `"${body.trim()}" has no colon after the field name: write "${word[1]}: ${word[2].trim()}"` };
      if (body.startsWith('-')) previous = undefined;
      continue;
    }
    const col = indent + key[1].length;
    const name = key[2];
    const value = (key[3] ?? '').trim();
    if (previous && !previous.opens && col > previous.col && !key[1])
      return {
        line: i,
        text:
          `wrong indentation: "${name}:" is indented by ${plural(indent, 'space')}, more than the field above it (${spaces(previous)}): ` +
          'fields of one block must start in the same column (YAML reads the deeper line as part of the value above)',
      };
    let popped: Key | undefined;
    while (open.length > 1 && open[open.length - 1].col > indent) popped = open.pop();
    const top = open[open.length - 1];
    const nested = previous?.opens === true && indent > top.col;
    if (top.col !== indent && !nested) {
      const around = [popped, top.line >= 0 ? top : undefined].filter((k): k is Key => k !== undefined);
      return {
        line: i,
        text:
          `wrong indentation: "${name}:" is indented by ${plural(indent, 'space')}, which lines up with no field above it` +
          (around.length ? ` (${around.map(spaces).join(', ')})` : '') +
          ': fields of one block must start in the same column',
      };
    }
    if (nested) open.push({ col: indent, line: i, name });
    else open[open.length - 1] = { col: indent, line: i, name };
    if (key[1]) open.push({ col, line: i, name });
    if (/^[|>]/.test(value)) blockScalarAbove = col;
    previous = { col, line: i, name, opens: OPENS_BLOCK.test(value) };
  }
  return undefined;
}
