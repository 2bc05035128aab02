/**
 * Build-time Markdown + KaTeX rendering, shared by the lecture and the exercise plugins.
 *
 * Math is written `$…$` (inline) or `$$…$$` (display) and rendered to HTML + MathML here, at build
 * time, so a reader needs no KaTeX JavaScript and screen readers get the MathML.
 */
import { Marked, type TokenizerAndRendererExtension } from 'marked';
import katex from 'katex';

/** A formula that KaTeX could not render, with where it was found. */
export class MathRenderError extends Error {
  constructor(
    readonly file: string,
    readonly formula: string,
    readonly reason: string,
  ) {
    super(`${file}: cannot render formula $${formula}$: ${reason}`);
    this.name = 'MathRenderError';
  }
}

/** Renders one TeX formula with the project's KaTeX settings; throws on any error. */
export function renderTex(tex: string, displayMode: boolean): string {
  return katex.renderToString(tex, {
    displayMode,
    throwOnError: true,
    output: 'htmlAndMathml',
    strict: 'ignore',
    trust: false,
  });
}

function mathExtensions(file: string): TokenizerAndRendererExtension[] {
  const render = (tex: string, display: boolean): string => {
    try {
      return renderTex(tex, display);
    } catch (error) {
      pendingMathError = new MathRenderError(file, tex, error instanceof Error ? error.message : String(error));
      throw pendingMathError;
    }
  };
  return [
    {
      name: 'blockMath',
      level: 'block',
      start: (src: string) => src.indexOf('$$'),
      tokenizer(src: string) {
        const match = /^\$\$([\s\S]+?)\$\$[^\S\n]*(?:\n|$)/.exec(src);
        if (match) return { type: 'blockMath', raw: match[0], text: match[1].trim() };
        return undefined;
      },
      renderer: (token) => `<div class="math-display">${render(token.text as string, true)}</div>\n`,
    },
    {
      name: 'inlineMath',
      level: 'inline',
      start: (src: string) => src.indexOf('$'),
      tokenizer(src: string) {
        const display = /^\$\$([\s\S]+?)\$\$/.exec(src);
        if (display) return { type: 'inlineMath', raw: display[0], text: display[1].trim(), display: true };
        const match = /^\$((?:\\.|[^\\$])+?)\$/.exec(src);
        if (match) return { type: 'inlineMath', raw: match[0], text: match[1].trim(), display: false };
        return undefined;
      },
      renderer: (token) => render(token.text as string, Boolean(token.display)),
    },
  ];
}

/**
 * Renders Markdown with `$…$` / `$$…$$` math to HTML.
 * @param source the Markdown text
 * @param file the file it came from, named in error messages
 * @throws MathRenderError when a formula does not render
 */
export function renderMarkdown(source: string, file = '<markdown>'): string {
  return withMathErrors(() => {
    const marked = new Marked({ gfm: true, async: false });
    marked.use({ extensions: mathExtensions(file) });
    return marked.parse(source, { async: false }) as string;
  });
}

/** Renders a single line of Markdown (no surrounding paragraph), e.g. a choice label or a title. */
export function renderMarkdownInline(source: string, file = '<markdown>'): string {
  return withMathErrors(() => {
    const marked = new Marked({ gfm: true, async: false });
    marked.use({ extensions: mathExtensions(file) });
    return marked.parseInline(source, { async: false }) as string;
  });
}

/** marked wraps renderer errors in its own message; surface our MathRenderError unchanged. */
let pendingMathError: MathRenderError | undefined;
function withMathErrors(run: () => string): string {
  pendingMathError = undefined;
  try {
    return run();
  } catch (error) {
    // marked appends its own text to the message of the object it caught: rethrow a clean copy.
    const math = pendingMathError as MathRenderError | undefined;
    throw math ? new MathRenderError(math.file, math.formula, math.reason) : error;
  } finally {
    pendingMathError = undefined;
  }
}
