/**
 * A small SVG line plot for the demos' graphs (q's components against α, angle travelled against t):
 * axes with ticks, labelled series, a vertical marker at the current value with a dot on each curve.
 * Pure DOM (no three.js, no canvas): it scales with its box, stays sharp, and works without WebGL.
 * Colours come from CSS classes (`plot-series--x` …) so the page's light and dark themes apply.
 */
import { h } from '../ui/dom';
import './plot.css';

const SVG_NS = 'http://www.w3.org/2000/svg';

function svg<K extends keyof SVGElementTagNameMap>(tag: K, attrs: Record<string, string | number> = {}, text?: string): SVGElementTagNameMap[K] {
  const el = document.createElementNS(SVG_NS, tag);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, String(v));
  if (text !== undefined) el.textContent = text;
  return el;
}

/** One curve of a plot. */
export interface PlotSeries {
  /** Legend text, e.g. "x" or "SLERP". */
  readonly name: string;
  /** CSS modifier giving the colour and dash, e.g. 'x' → class `plot-series--x`. */
  readonly kind: string;
}

/** Options of `createPlot`. */
export interface PlotOptions {
  /** Heading above the plot, also its accessible name. */
  readonly title: string;
  readonly xLabel: string;
  readonly xMin: number;
  readonly xMax: number;
  readonly yMin: number;
  readonly yMax: number;
  readonly xTicks: readonly number[];
  readonly yTicks: readonly number[];
  /** Tick label text (default: the number). */
  readonly formatX?: (v: number) => string;
  readonly formatY?: (v: number) => string;
  readonly series: readonly PlotSeries[];
  /** Drawing height in SVG units (the width is 320); default 150. */
  readonly height?: number;
}

/** A mounted plot. */
export interface Plot {
  readonly element: HTMLElement;
  /** Replaces the points of series `index` (in data coordinates). */
  setSeries(index: number, points: readonly (readonly [number, number])[]): void;
  /** Moves the marker to x; `ys` puts a dot on each series (null hides that dot). */
  setMarker(x: number, ys: readonly (number | null)[]): void;
  /** Changes the y range (e.g. when the long way round needs 360°) and redraws the grid. */
  setYRange(yMin: number, yMax: number, yTicks: readonly number[]): void;
  /** Puts a short text note at (x, y) in data coordinates, replacing the notes given before. */
  setNotes(notes: readonly { x: number; y: number; text: string }[]): void;
}

const WIDTH = 320;
const PAD = { left: 40, right: 12, top: 8, bottom: 28 };

/**
 * The SVG scales with its box, and its text with it; this tells the CSS how many CSS px one SVG unit
 * is (`--plot-unit`), so tick labels are sized in screen pixels (plot.css) and stay readable on a phone.
 */
function keepTextSizeOnScreen(root: SVGSVGElement, height: number): void {
  if (typeof ResizeObserver === 'undefined') return;
  new ResizeObserver(() => {
    const box = root.getBoundingClientRect();
    // preserveAspectRatio "meet": the drawing is scaled by the smaller of the two ratios.
    const unit = Math.min(box.width / WIDTH, box.height / height);
    if (unit > 0) root.style.setProperty('--plot-unit', unit.toFixed(3));
  }).observe(root);
}

/** Creates a plot (an HTML `figure` with an SVG and a legend). */
export function createPlot(options: PlotOptions): Plot {
  const height = options.height ?? 150;
  let { yMin, yMax } = options;
  let yTicks = options.yTicks;
  const fx = options.formatX ?? ((v: number) => String(v));
  const fy = options.formatY ?? ((v: number) => String(v));
  const px = (x: number): number => PAD.left + ((x - options.xMin) / (options.xMax - options.xMin)) * (WIDTH - PAD.left - PAD.right);
  const py = (y: number): number => PAD.top + ((yMax - y) / (yMax - yMin)) * (height - PAD.top - PAD.bottom);

  const root = svg('svg', { viewBox: `0 0 ${WIDTH} ${height}`, class: 'plot-svg', role: 'img', 'aria-label': options.title });
  const grid = svg('g', { class: 'plot-grid' });
  const notes = svg('g', { class: 'plot-notes' });
  const curves = options.series.map((s) => svg('polyline', { class: `plot-series plot-series--${s.kind}`, fill: 'none' }));
  const marker = svg('line', { class: 'plot-marker' });
  const dots = options.series.map((s) => svg('circle', { class: `plot-dot plot-series--${s.kind}`, r: 3.2 }));
  const curveGroup = svg('g');
  curveGroup.append(...curves);
  const dotGroup = svg('g');
  dotGroup.append(...dots);
  root.append(grid, notes, curveGroup, marker, dotGroup);
  const data: (readonly (readonly [number, number])[])[] = options.series.map(() => []);

  function drawGrid(): void {
    grid.replaceChildren();
    for (const x of options.xTicks) {
      grid.append(svg('line', { x1: px(x), x2: px(x), y1: PAD.top, y2: height - PAD.bottom, class: 'plot-gridline' }));
      // The end ticks' labels start at the left edge and end at the right one: centred, "720°" ran
      // past a phone's plot, and "0°" crowded the y axis's lowest label.
      const anchor = x === options.xMin ? 'start' : x === options.xMax ? 'end' : 'middle';
      grid.append(svg('text', { x: px(x), y: height - PAD.bottom + 12, 'text-anchor': anchor, class: 'plot-tick' }, fx(x)));
    }
    for (const y of yTicks) {
      grid.append(svg('line', { x1: PAD.left, x2: WIDTH - PAD.right, y1: py(y), y2: py(y), class: y === 0 ? 'plot-gridline plot-zero' : 'plot-gridline' }));
      grid.append(svg('text', { x: PAD.left - 4, y: py(y) + 3.5, 'text-anchor': 'end', class: 'plot-tick' }, fy(y)));
    }
    grid.append(svg('text', { x: WIDTH - PAD.right, y: height - 2, 'text-anchor': 'end', class: 'plot-axis-label' }, options.xLabel));
  }

  function drawCurve(i: number): void {
    curves[i].setAttribute('points', data[i].map(([x, y]) => `${px(x).toFixed(1)},${py(y).toFixed(1)}`).join(' '));
  }

  drawGrid();
  const legend = h(
    'p',
    { class: 'plot-legend', 'aria-hidden': 'true' },
    ...options.series.map((s) => h('span', { class: `plot-legend-item plot-legend--${s.kind}` }, h('span', { class: 'plot-swatch' }), s.name)),
  );
  const element = h('figure', { class: 'plot' }, h('figcaption', { class: 'plot-title' }, options.title), legend);
  element.insertBefore(root, legend);
  keepTextSizeOnScreen(root, height);

  let lastMarker: { x: number; ys: readonly (number | null)[] } = { x: options.xMin, ys: [] };
  const plot: Plot = {
    element,
    setSeries(index, points) {
      data[index] = points;
      drawCurve(index);
    },
    setMarker(x, ys) {
      lastMarker = { x, ys };
      marker.setAttribute('x1', String(px(x)));
      marker.setAttribute('x2', String(px(x)));
      marker.setAttribute('y1', String(PAD.top));
      marker.setAttribute('y2', String(height - PAD.bottom));
      dots.forEach((dot, i) => {
        const y = ys[i];
        if (y === null || y === undefined) {
          dot.setAttribute('visibility', 'hidden');
          return;
        }
        dot.setAttribute('visibility', 'visible');
        dot.setAttribute('cx', String(px(x)));
        dot.setAttribute('cy', String(py(y)));
      });
    },
    setYRange(min, max, ticks) {
      if (min === yMin && max === yMax) return;
      yMin = min;
      yMax = max;
      yTicks = ticks;
      drawGrid();
      data.forEach((_, i) => drawCurve(i));
      plot.setMarker(lastMarker.x, lastMarker.ys);
    },
    setNotes(list) {
      notes.replaceChildren(
        ...list.map((n) => svg('text', { x: px(n.x), y: py(n.y), 'text-anchor': 'middle', class: 'plot-note' }, n.text)),
      );
    },
  };
  return plot;
}
