/**
 * `<rotation-exercise name="id">`: an exercise embedded in a slide. The element itself is light (it
 * imports only the index): it shows a link to the exercise page, and loads the widget (and its data)
 * when it first comes near the viewport. It disposes the widget, with any WebGL context, when it
 * leaves the page. Optional `seed="N"` picks a variant.
 */
import exercises from 'virtual:exercises-index';

type Widget = { dispose(): void };

class RotationExerciseElement extends HTMLElement {
  private widget: Widget | null = null;
  private observer: IntersectionObserver | null = null;
  private generation = 0;

  connectedCallback(): void {
    const id = this.getAttribute('name') ?? '';
    const info = exercises.find((e) => e.id === id);
    const link = document.createElement('a');
    link.href = `#/exercise/${id}`;
    link.textContent = info ? `Exercise: ${info.title}` : `Exercise "${id}" (not found)`;
    const p = document.createElement('p');
    p.className = 'exercise-placeholder';
    p.append(link);
    this.replaceChildren(p);
    if (!info) return;
    if (typeof IntersectionObserver === 'undefined') {
      void this.load(id);
      return;
    }
    this.observer = new IntersectionObserver(
      (entries) => {
        if (entries.some((e) => e.isIntersecting)) {
          this.observer?.disconnect();
          this.observer = null;
          void this.load(id);
        }
      },
      { rootMargin: '200px' },
    );
    this.observer.observe(this);
  }

  disconnectedCallback(): void {
    this.generation++;
    this.observer?.disconnect();
    this.observer = null;
    this.widget?.dispose();
    this.widget = null;
  }

  private async load(id: string): Promise<void> {
    const mine = ++this.generation;
    try {
      const [{ loadFull }, { mountExerciseWidget }] = await Promise.all([import('./widget/load'), import('./widget/widget')]);
      const loaded = await loadFull(id);
      if (mine !== this.generation || !this.isConnected || !loaded) return;
      const seedAttr = this.getAttribute('seed');
      const seed = seedAttr && /^\d{1,9}$/.test(seedAttr) ? Number(seedAttr) : undefined;
      const host = document.createElement('div');
      this.replaceChildren(host);
      this.widget = mountExerciseWidget(host, loaded.exercise, { seed, embedded: true, grader: loaded.grader });
    } catch (error) {
      if (mine !== this.generation) return;
      const p = document.createElement('p');
      p.className = 'exercise-placeholder';
      p.textContent = `This exercise could not be loaded (${error instanceof Error ? error.message : 'unknown error'}). `;
      const link = document.createElement('a');
      link.href = `#/exercise/${id}`;
      link.textContent = 'Open it on its own page';
      p.append(link);
      this.replaceChildren(p);
    }
  }
}

if (!customElements.get('rotation-exercise')) customElements.define('rotation-exercise', RotationExerciseElement);
export {};
