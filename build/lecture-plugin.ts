/**
 * Vite plugin for the lecture: turns the slide content files `src/lecture/slides/<n>.md` into modules.
 *
 * - `virtual:slides-index` lists every slide (number, title, added, the KaTeX fonts its math uses)
 *   without its content: the shell and the overview need only this, so it stays a few hundred bytes.
 * - `virtual:slide/<n>` is one slide, rendered at build time (Markdown + KaTeX → HTML + MathML): its
 *   title, body HTML and speaker-notes HTML. One chunk per slide, so a text slide downloads only itself.
 * - `virtual:slides-content` maps each slide number to a lazy loader of its `virtual:slide/<n>` chunk.
 *
 * Slide file format (see src/lecture/README.md): YAML front matter with `title:` (required) and
 * `added: true` (for slides this site added to the deck), then the Markdown body, then optionally a
 * line `Note:` followed by the speaker notes (as in reveal.js Markdown).
 */
import { readdirSync, readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Plugin } from 'vite';
import { parse as parseYaml } from 'yaml';
import { demoFolderNames } from './demo-folders.ts';

const DEMO_NAMES = demoFolderNames();
import { renderMarkdown, renderMarkdownInline, type Removal } from './markdown.ts';
import { locateRemoval } from './sanitize.ts';
// Declared once, for the browser and for this plugin, in src/lecture/virtual-slides.d.ts and src/virtual-modules.d.ts.
import type { RenderedSlide } from 'virtual:slides-content';
import type { SlideInfo } from 'virtual:slides-index';

// import.meta.url, not __dirname: this file is also loaded as an ES module (Playwright specs import it).
const SLIDES_DIR = resolve(fileURLToPath(new URL('.', import.meta.url)), '../src/lecture/slides');
const INDEX_ID = 'virtual:slides-index';
const CONTENT_ID = 'virtual:slides-content';
const SLIDE_PREFIX = 'virtual:slide/';

/** A slide content file, split into its parts but not rendered. */
export interface SlideSource {
  readonly n: number;
  readonly title: string;
  readonly added: boolean;
  /** An added slide that stands in for an original slide whose content was lost (badge "reconstructed"). */
  readonly reconstructed: boolean;
  /** Markdown of the slide body (without the title heading, which the renderer adds as the one h1). */
  readonly body: string;
  /** Markdown of the speaker notes ('' when there are none). */
  readonly notes: string;
  /** 1-based line of the file where `title:` is, `body` starts, and `notes` start (for messages). */
  readonly titleLine?: number;
  readonly bodyLine?: number;
  readonly notesLine?: number;
}

/** A slide file that cannot be read; the message names the file and what is wrong. */
export class SlideFormatError extends Error {
  constructor(file: string, problem: string) {
    super(`${file}: ${problem}`);
    this.name = 'SlideFormatError';
  }
}

const FRONT_MATTER = /^---\r?\n([\s\S]*?)\r?\n---[^\S\n]*(?:\r?\n|$)/;
const NOTES_LINE = /^Note:[^\S\n]*$/m;

/** Splits a slide file into front matter, body and notes; throws SlideFormatError on malformed input. */
export function parseSlideFile(text: string, file: string): SlideSource {
  const name = /(\d+)\.md$/.exec(file);
  if (!name) throw new SlideFormatError(file, 'a slide file must be named <number>.md, e.g. 47.md');
  const fm = FRONT_MATTER.exec(text);
  if (!fm) throw new SlideFormatError(file, 'missing front matter: start the file with ---, a line "title: …", and ---');
  let meta: unknown;
  try {
    meta = parseYaml(fm[1]);
  } catch (error) {
    throw new SlideFormatError(file, `the front matter is not valid YAML: ${error instanceof Error ? error.message : String(error)}`);
  }
  if (typeof meta !== 'object' || meta === null) throw new SlideFormatError(file, 'the front matter must be key: value lines');
  const { title, added, reconstructed, ...rest } = meta as Record<string, unknown>;
  if (typeof title !== 'string' || title.trim() === '') throw new SlideFormatError(file, 'the front matter needs a non-empty "title:"');
  if (added !== undefined && typeof added !== 'boolean') throw new SlideFormatError(file, '"added:" must be true or false');
  if (reconstructed !== undefined && typeof reconstructed !== 'boolean') throw new SlideFormatError(file, '"reconstructed:" must be true or false');
  if (reconstructed === true && added !== true) throw new SlideFormatError(file, '"reconstructed: true" is for an added slide that replaces a lost one: add "added: true" too');
  const unknown = Object.keys(rest);
  if (unknown.length) throw new SlideFormatError(file, `unknown front-matter key(s): ${unknown.join(', ')} (known: title, added, reconstructed)`);

  const after = text.slice(fm[0].length);
  const notesAt = after.search(NOTES_LINE);
  const body = notesAt < 0 ? after : after.slice(0, notesAt);
  const notes = notesAt < 0 ? '' : after.slice(notesAt).replace(NOTES_LINE, '');
  // The renderer writes the title as the slide's single h1; a second one would break the outline.
  if (/^#[^#]/m.test(body.replace(/^```[\s\S]*?^```/gm, '')) || /<h1[\s>]/i.test(body)) {
    throw new SlideFormatError(file, 'the body must not contain a level-1 heading ("# …"): the title is the slide\'s h1; use ## for sub-headings');
  }
  for (const match of body.matchAll(/<rotation-demo\b[^>]*>/g)) {
    const demo = /\bname="([^"]*)"/.exec(match[0])?.[1];
    if (!demo || !(DEMO_NAMES as readonly string[]).includes(demo)) {
      throw new SlideFormatError(file, `unknown demo in ${match[0]}: use one of ${DEMO_NAMES.join(', ')}`);
    }
  }
  // Lines before a position in the file, for messages that name a line.
  const lineAt = (offset: number) => text.slice(0, offset).split('\n').length;
  const bodyStart = text.indexOf(body.trim(), fm[0].length);
  const notesStart = notesAt < 0 ? undefined : text.indexOf(notes.trim(), fm[0].length + notesAt);
  return {
    n: Number(name[1]),
    title: title.trim(),
    added: added === true,
    reconstructed: reconstructed === true,
    body: body.trim(),
    notes: notes.trim(),
    titleLine: lineAt(Math.max(0, fm[0].search(/^title:/m))),
    bodyLine: lineAt(bodyStart),
    ...(notesStart === undefined ? {} : { notesLine: lineAt(notesStart) }),
  };
}

/**
 * Post-processes rendered HTML: wide tables get a keyboard-scrollable container (phones), so the page
 * itself never scrolls sideways.
 */
function wrapTables(html: string): string {
  return html
    .replace(/<table(\s[^>]*)?>/g, (open) => `<div class="table-scroll" role="region" aria-label="Table (scrolls sideways)" tabindex="0">${open}`)
    .replace(/<\/table>/g, '</table></div>');
}

/**
 * Lets long inline code (API names such as `Quaternion.FromToRotation(from, to)`) wrap after a dot or a
 * parenthesis on a phone instead of at an arbitrary letter. Inline code is `<code>` without attributes
 * (code blocks are `<pre><code class=…>`), and its text is already HTML-escaped by marked.
 */
function breakableCode(html: string): string {
  return html.replace(/<code>([^<]*)<\/code>/g, (_, inner: string) => `<code>${inner.replace(/([.(])(?=[^\s)])/g, '$1<wbr>')}</code>`);
}

/**
 * Renders one slide source to HTML (math by KaTeX at build time, throwOnError).
 * @throws SlideFormatError naming the line and the element when the content allowlist (build/sanitize.ts) removes anything
 */
export function renderSlide(source: SlideSource, file = `${source.n}.md`): RenderedSlide {
  const problems: string[] = [];
  // Slides are the site's own content too: anything the allowlist removes fails the build, by line.
  const collect = (where: string, text: string, firstLine: number | undefined) => ({
    onRemoved: (removed: readonly Removal[]) => {
      const lines = text.split('\n');
      for (const r of removed) {
        const i = locateRemoval(lines, r);
        const line = i === undefined || firstLine === undefined ? '' : `line ${firstLine + i}, `;
        problems.push(`${line}${where}: removed ${r.what}: ${r.why}`);
      }
    },
  });
  const slide: RenderedSlide = {
    n: source.n,
    title: source.title,
    added: source.added,
    reconstructed: source.reconstructed,
    titleHtml: renderMarkdownInline(source.title, file, collect('the title', source.title, source.titleLine)),
    html: breakableCode(wrapTables(renderMarkdown(source.body, file, collect('the body', source.body, source.bodyLine)))),
    notesHtml: source.notes ? renderMarkdown(source.notes, `${file} (notes)`, collect('the notes', source.notes, source.notesLine)) : '',
  };
  if (problems.length) throw new SlideFormatError(file, problems.join(`\n${file}: `));
  return slide;
}

/** Reads and parses every slide file in deck order. */
export function readSlideSources(dir = SLIDES_DIR): SlideSource[] {
  return readdirSync(dir)
    .filter((f) => /^\d+\.md$/.test(f))
    .map((f) => parseSlideFile(readFileSync(join(dir, f), 'utf8'), join(dir, f)))
    .sort((a, b) => a.n - b.n);
}

/** A slide's entry in the index without its fonts: number, title and the `added` / `reconstructed` flags. */
type IndexEntry = Omit<SlideInfo, 'mathFonts'>;

const indexEntry = ({ n, title, added, reconstructed }: SlideSource): IndexEntry => ({ n, title, added, reconstructed });

/** Reads the number, title and `added` / `reconstructed` flags of every slide file, in deck order. */
export function readSlideIndex(dir = SLIDES_DIR): IndexEntry[] {
  return readSlideSources(dir).map(indexEntry);
}

/** A KaTeX font face that a slide's math is sure to use: `main` (digits, operators), `math-italic` (variables). */
export type MathFont = SlideInfo['mathFonts'][number];

/**
 * The KaTeX fonts that rendered slide HTML uses, of the two that nearly every formula needs. The shell
 * asks for them as soon as the slide's route is known (src/app/math-fonts.ts), so they arrive before
 * the slide is first laid out instead of being discovered by that layout: laid out with the fallback
 * fonts first, a slide was laid out again, and its formulas re-fitted, when they came.
 */
export function mathFontsOf(html: string): MathFont[] {
  const fonts: MathFont[] = [];
  if (/class="katex"/.test(html)) fonts.push('main');
  if (/class="[^"]*\bmathnormal\b/.test(html)) fonts.push('math-italic');
  return fonts;
}

/** The slide index with each slide's math fonts (renders every slide: for the index module only). */
function readSlideIndexWithFonts(dir = SLIDES_DIR): SlideInfo[] {
  return readSlideSources(dir).map((source) => {
    const slide = renderSlide(source, join(dir, `${source.n}.md`));
    return { ...indexEntry(source), mathFonts: mathFontsOf(slide.titleHtml + slide.html) };
  });
}

/** Watches each slide file (watching the folder itself would make Vite's dev server try to import it). */
function watchSlideFiles(add: (file: string) => void): void {
  for (const f of readdirSync(SLIDES_DIR)) if (/^\d+\.md$/.test(f)) add(join(SLIDES_DIR, f));
}

export function lecturePlugin(): Plugin {
  return {
    name: 'rotations-lecture',
    configureServer(server) {
      // A slide file added or removed changes the index and the loaders: rebuild them and reload the page.
      server.watcher.add(SLIDES_DIR);
      const onChange = (file: string) => {
        if (!/[\\/]src[\\/]lecture[\\/]slides[\\/]\d+\.md$/.test(file)) return;
        for (const id of [INDEX_ID, CONTENT_ID]) {
          const mod = server.moduleGraph.getModuleById('\0' + id);
          if (mod) server.moduleGraph.invalidateModule(mod);
        }
        server.ws.send({ type: 'full-reload' });
      };
      server.watcher.on('add', onChange);
      server.watcher.on('unlink', onChange);
    },
    resolveId(id) {
      if (id === INDEX_ID || id === CONTENT_ID || id.startsWith(SLIDE_PREFIX)) return '\0' + id;
      return undefined;
    },
    load(id) {
      if (!id.startsWith('\0')) return undefined;
      const key = id.slice(1);
      if (key === INDEX_ID) {
        watchSlideFiles((f) => this.addWatchFile(f));
        return `export default ${JSON.stringify(readSlideIndexWithFonts())};`;
      }
      if (key === CONTENT_ID) {
        watchSlideFiles((f) => this.addWatchFile(f));
        const entries = readSlideIndex().map(({ n }) => `  ${n}: () => import(${JSON.stringify(SLIDE_PREFIX + n)}),`);
        return `/** Lazy loaders, one chunk per slide. */\nexport default {\n${entries.join('\n')}\n};`;
      }
      if (key.startsWith(SLIDE_PREFIX)) {
        const n = key.slice(SLIDE_PREFIX.length);
        if (!/^\d+$/.test(n)) this.error(`${key}: not a slide number`);
        const file = join(SLIDES_DIR, `${n}.md`);
        this.addWatchFile(file);
        const slide = renderSlide(parseSlideFile(readFileSync(file, 'utf8'), file), file);
        return `export default ${JSON.stringify(slide)};`;
      }
      return undefined;
    },
  };
}
