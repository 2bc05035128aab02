/**
 * Finds `$` math that is opened and never closed in the Markdown body of an exercise file. Marked
 * would print such a `$` as text and swallow nothing, so the formula silently shows as raw TeX;
 * an author wants the line instead.
 */

/**
 * The 1-based file line of every `$` or `$$` that opens math and is not closed.
 * Inline `$…$` must close in its paragraph; display `$$…$$` may span paragraphs. Code (fenced
 * blocks and `backtick` spans) and escaped `\$` are not math.
 * @param lines the body lines of the file
 * @param firstLine the file line number of `lines[0]`
 */
export function unclosedMathLines(lines: readonly string[], firstLine: number): number[] {
  const found: number[] = [];
  let fence: string | undefined;
  let inline: number | undefined;
  let display: number | undefined;
  lines.forEach((raw, i) => {
    const f = /^\s*(```|~~~)/.exec(raw)?.[1];
    if (f && (fence === undefined || fence === f)) {
      fence = fence ? undefined : f;
      return;
    }
    if (fence !== undefined) return;
    if (raw.trim() === '' || /^##\s/.test(raw.trim())) {
      // A paragraph (or section) ends: an inline formula cannot continue past it.
      if (inline !== undefined) found.push(inline);
      inline = undefined;
      if (/^##\s/.test(raw.trim()) && display !== undefined) found.push(display), (display = undefined);
      return;
    }
    const line = raw.replace(/`[^`]*`/g, '').replace(/\\./g, '');
    for (let k = 0; k < line.length; k++) {
      if (line[k] !== '$') continue;
      if (line[k + 1] === '$' && inline === undefined) {
        display = display === undefined ? i + firstLine : undefined;
        k++;
      } else if (display === undefined) inline = inline === undefined ? i + firstLine : undefined;
    }
  });
  if (inline !== undefined) found.push(inline);
  if (display !== undefined) found.push(display);
  return found.sort((a, b) => a - b);
}
