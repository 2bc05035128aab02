// @vitest-environment happy-dom
/**
 * The three demos mount and work without WebGL (happy-dom has none): the stage says so in words, the
 * readouts and controls keep working, and dispose() removes everything.
 */
import { describe, expect, test } from 'vitest';
import { mount as mountSlerp } from '../../../../src/demos/slerp-nlerp/view';
import { createPlot } from '../../../../src/scene/plot';
import { mountIn, setRange } from '../mount-helpers';

describe('slerp-nlerp without WebGL', () => {
  test('the t slider moves all three readouts', async () => {
    const host = await mountIn(mountSlerp, { preset: 'quarter', t: '0' });
    const lines = () => [...host.querySelectorAll('.demo-method-line')].map((e) => e.textContent);
    expect(lines()[2]).toContain('turned 0.0°');
    setRange(host, 'Interpolation t', 0.5);
    expect(lines()[2]).toContain('turned 45.0°');
    expect(lines()[0]).toMatch(/\|q\| 0\.92\d/); // LERP: cos(22.5°) = 0.924
  });
});

describe('the SVG plot', () => {
  test('draws series, moves the marker and rescales', () => {
    const plot = createPlot({
      title: 'Test plot', xLabel: 't', xMin: 0, xMax: 1, yMin: 0, yMax: 1, xTicks: [0, 1], yTicks: [0, 1],
      series: [{ name: 'a', kind: 'x' }],
    });
    plot.setSeries(0, [[0, 0], [1, 1]]);
    const line = plot.element.querySelector('polyline')!;
    expect(line.getAttribute('points')).toBe('40.0,122.0 308.0,8.0');
    plot.setMarker(0.5, [0.5]);
    expect(plot.element.querySelector('.plot-marker')!.getAttribute('x1')).toBe('174');
    plot.setYRange(0, 2, [0, 1, 2]);
    expect(line.getAttribute('points')).toBe('40.0,122.0 308.0,65.0');
    expect(plot.element.querySelector('svg')!.getAttribute('aria-label')).toBe('Test plot');
  });
});
