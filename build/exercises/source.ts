/**
 * Splits an exercise file into its YAML front matter and the Markdown sections of its body:
 * the prompt (everything before the first `## Hint` or `## Solution`), the hints, and the solution.
 */

/** The pieces of an exercise file, still as text. */
export interface SourceParts {
  /** The YAML between the `---` lines. */
  readonly frontMatter: string;
  /** 1-based line number in the file where the YAML starts (for messages). */
  readonly frontMatterLine: number;
  /** The body lines after the closing `---`, as written (for checks that report file lines). */
  readonly bodyLines: readonly string[];
  /** 1-based line number in the file of `bodyLines[0]`. */
  readonly bodyLine: number;
  readonly prompt: string;
  readonly hints: readonly string[];
  readonly solution?: string;
}

/** A problem with the layout of the file (no front matter, two solutions…), phrased for its author. */
export class SourceLayoutError extends Error {
  override name = 'SourceLayoutError';
}

const SECTION = /^##\s+(hint|solution)\b[^\n]*$/i;

/**
 * Splits `text` into front matter and body sections.
 * @throws SourceLayoutError when the file does not start with a `---` front matter block or has two solutions
 */
export function splitSource(text: string): SourceParts {
  const lines = text.replace(/^\uFEFF/, '').split(/\r?\n/);
  if (lines[0]?.trim() !== '---')
    throw new SourceLayoutError('the file must start with a front matter block: a line "---", the YAML fields, and another "---"');
  const end = lines.findIndex((line, i) => i > 0 && line.trim() === '---');
  if (end < 0) throw new SourceLayoutError('the front matter block is not closed: add a line "---" after the YAML fields');
  const frontMatter = lines.slice(1, end).join('\n');
  const body = lines.slice(end + 1);

  const prompt: string[] = [];
  const hints: string[][] = [];
  let solution: string[] | undefined;
  let current = prompt;
  let fence: string | undefined;
  for (const line of body) {
    // Headings inside fenced code blocks are code, not sections.
    const f = /^\s*(```|~~~)/.exec(line)?.[1];
    if (f && (fence === undefined || fence === f)) fence = fence ? undefined : f;
    const m = fence === undefined ? SECTION.exec(line.trim()) : null;
    if (m) {
      if (m[1].toLowerCase() === 'hint') {
        if (solution) throw new SourceLayoutError('a "## Hint" section comes after "## Solution": put the hints before the solution');
        hints.push((current = []));
      } else {
        if (solution) throw new SourceLayoutError('the body has two "## Solution" sections');
        solution = current = [];
      }
      continue;
    }
    current.push(line);
  }
  const join = (l: string[]) => l.join('\n').trim();
  return {
    frontMatter,
    frontMatterLine: 2,
    bodyLines: body,
    bodyLine: end + 2,
    prompt: join(prompt),
    hints: hints.map(join),
    solution: solution ? join(solution) : undefined,
  };
}
