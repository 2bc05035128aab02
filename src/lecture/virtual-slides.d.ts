/** Modules generated at build time by build/lecture-plugin.ts (besides virtual:slides-index). */

declare module 'virtual:slide/*' {
  /** One slide rendered at build time (Markdown + KaTeX → HTML + MathML). */
  const slide: {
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
  };
  export default slide;
}

declare module 'virtual:slides-content' {
  /** A rendered slide (the default export of `virtual:slide/<n>`). */
  export interface RenderedSlide {
    readonly n: number;
    readonly title: string;
    readonly added: boolean;
    /** An added slide that replaces a lost original (badge "reconstructed"). */
    readonly reconstructed: boolean;
    readonly titleHtml: string;
    readonly html: string;
    readonly notesHtml: string;
  }
  /** Lazy loaders of the slides, keyed by slide number: one chunk per slide. */
  const loaders: Readonly<Record<number, () => Promise<{ default: RenderedSlide }>>>;
  export default loaders;
}
