/**
 * Small DOM helpers. Text always goes in as text (never as HTML), so no user input can inject markup;
 * the only HTML the site inserts is what the build rendered from its own content files (`trustedHtml`).
 */

type Attrs = Record<string, string | number | boolean | undefined | null>;
type Child = Node | string | number | null | undefined | false;

/** Creates an element with attributes (`false`/`null`/`undefined` omitted) and text or node children. */
export function h<K extends keyof HTMLElementTagNameMap>(tag: K, attrs: Attrs = {}, ...children: Child[]): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  for (const [name, value] of Object.entries(attrs)) {
    if (value === false || value === null || value === undefined) continue;
    el.setAttribute(name, value === true ? '' : String(value));
  }
  for (const child of children) {
    if (child === null || child === undefined || child === false) continue;
    el.append(typeof child === 'object' ? child : String(child));
  }
  return el;
}

/**
 * Puts HTML that the build produced from the project's own content (Markdown + KaTeX) into `el`.
 * Never pass anything a user typed: use text nodes for that.
 */
export function setTrustedHtml(el: Element, html: string): void {
  // The one sanctioned HTML sink: content rendered at build time from files in the repository.
  el.innerHTML = html; // trusted-html
}

/**
 * Sets an element's text only when it differs: rewriting the same text still replaces the text node
 * and makes the browser lay the page out again, which adds up in handlers that run per pointer move.
 */
export function setText(el: Element, text: string): void {
  if (el.textContent !== text) el.textContent = text;
}
