/**
 * Modules generated at build time by build/lecture-plugin.ts (besides virtual:slides-index).
 * `RenderedSlide` is declared here once; the plugin imports it from `virtual:slides-content`.
 */

declare module 'virtual:slides-content' {
  /** One slide rendered at build time (Markdown + KaTeX → HTML + MathML). */
  export interface RenderedSlide {
    readonly n: number;
    readonly title: string;
    readonly added: boolean;
    /** An added slide that replaces a lost original (badge "reconstructed"). */
    readonly reconstructed: boolean;
    /** The title as HTML (it may contain math). */
    readonly titleHtml: string;
    /** The slide body as HTML, without the title. */
    readonly html: string;
    /** The speaker notes as HTML ('' when the slide has none). */
    readonly notesHtml: string;
  }
  /** Lazy loaders of the slides, keyed by slide number: one chunk per slide. */
  const loaders: Readonly<Record<number, () => Promise<{ default: RenderedSlide }>>>;
  export default loaders;
}

declare module 'virtual:slide/*' {
  import type { RenderedSlide } from 'virtual:slides-content';
  /** One slide: the default export is its `RenderedSlide`. */
  const slide: RenderedSlide;
  export default slide;
}
