// Placeholder for the <rotation-demo name="…"> custom element (the demo stage replaces this file).
// It must stay light: it may import names.ts, never three.js; it loads the demo lazily.
if (!customElements.get('rotation-demo')) {
  customElements.define(
    'rotation-demo',
    class extends HTMLElement {
      connectedCallback(): void {
        this.textContent = `Demo: ${this.getAttribute('name') ?? ''}`;
      }
    },
  );
}
export {};
