/**
 * The page structure every demo uses, so all demos look and behave alike: a figure (the stage's
 * canvas and its views) next to a panel of readouts, controls and a text description. On a narrow
 * container (a 375 px phone, or a narrow slide column) the panel stacks below the figure.
 */
import { h } from '../ui/dom';
import './demo.css';

/** The elements of a demo's layout. */
export interface DemoLayout {
  /** The outermost element, appended to the mount host. */
  readonly root: HTMLElement;
  /** The figure: give it to `createStage` (3D) or draw SVG into `views[0]` (2D). */
  readonly figure: HTMLElement;
  /** One element per view, laid out side by side in the figure (stacked on phones). */
  readonly views: HTMLElement[];
  /** The side panel (readouts, controls, description). */
  readonly panel: HTMLElement;
  /** Where the live numbers go. */
  readonly readouts: HTMLElement;
  /** Where the sliders and buttons go. */
  readonly controls: HTMLElement;
  /** Sets the text description of what the figure shows (for screen readers and everyone). */
  describe(text: string): void;
  /** Removes the layout from the page. */
  remove(): void;
}

/** Options of `createLayout`. */
export interface LayoutOptions {
  /** Accessible name of the demo region, e.g. "Gimbal lock demo". */
  readonly label: string;
  /** True inside a slide (compact), false on the demo's own page. */
  readonly embedded: boolean;
  /** Captions of the views (one view per caption; default one view without caption). */
  readonly viewCaptions?: readonly string[];
}

let nextId = 0;

/** Builds the layout inside `host` and returns its parts. */
export function createLayout(host: HTMLElement, options: LayoutOptions): DemoLayout {
  const id = `demo-${++nextId}`;
  const captions = options.viewCaptions ?? [''];
  const views = captions.map((caption) =>
    h('div', { class: 'demo-view' }, caption ? h('span', { class: 'demo-view-caption', 'aria-hidden': 'true' }, caption) : null),
  );
  // The long text description is for screen readers (the figure's aria-describedby) and for print;
  // on screen a "Describe the picture" button shows it to anyone who wants the picture in words (what to
  // try is the Try-this line above the figure, contract.ts).
  const description = h('p', { class: 'demo-description is-collapsed', id: `${id}-description` });
  const describeButton = h('button', { type: 'button', class: 'demo-describe', 'aria-expanded': 'false', 'aria-controls': `${id}-description` }, 'Describe the picture');
  describeButton.addEventListener('click', () => {
    const open = describeButton.getAttribute('aria-expanded') !== 'true';
    describeButton.setAttribute('aria-expanded', String(open));
    description.classList.toggle('is-collapsed', !open);
  });
  const figure = h('div', { class: 'demo-figure', 'data-views': views.length, 'aria-describedby': `${id}-description` }, ...views);
  const readouts = h('div', { class: 'demo-readouts' });
  const controls = h('div', { class: 'demo-controls' });
  const panel = h('div', { class: 'demo-panel' }, readouts, controls, h('div', { class: 'demo-describe-row' }, describeButton), description);
  const root = h(
    'section',
    { class: `demo ${options.embedded ? 'demo--embedded' : 'demo--page'}`, 'aria-label': options.label },
    figure,
    panel,
  );
  host.append(root);
  return {
    root,
    figure,
    views,
    panel,
    readouts,
    controls,
    describe(text) {
      if (description.textContent !== text) description.textContent = text;
    },
    remove: () => root.remove(),
  };
}
