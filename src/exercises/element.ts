// Placeholder for the <rotation-exercise name="…"> custom element (the exercise widget replaces this file).
// It must stay light: it loads the exercise engine lazily.
if (!customElements.get('rotation-exercise')) {
  customElements.define(
    'rotation-exercise',
    class extends HTMLElement {
      connectedCallback(): void {
        const id = this.getAttribute('name') ?? '';
        const link = document.createElement('a');
        link.href = `#/exercise/${id}`;
        link.textContent = `Exercise: ${id}`;
        this.replaceChildren(link);
      }
    },
  );
}
export {};
