// @vitest-environment happy-dom
/**
 * The three demos mount and work without WebGL (happy-dom has none): the stage says so in words, the
 * readouts and controls keep working, and dispose() removes everything.
 */
import { describe, expect, test } from 'vitest';
import { mount as mountDoubleCover } from '../../../../src/demos/double-cover/view';
import { disposeMounted, mountIn, setRange } from '../mount-helpers';

describe('double-cover without WebGL', () => {
  test('says there is no WebGL, and the readout still reports q = −q₀ at 360°', async () => {
    const host = await mountIn(mountDoubleCover, { alpha: '360' });
    expect(host.textContent).toContain('needs WebGL');
    expect(host.querySelector('[data-testid="cover-status"]')!.textContent).toMatch(/^q = −q₀/);
    setRange(host, 'Turn α', 720);
    expect(host.querySelector('[data-testid="cover-status"]')!.textContent).toMatch(/^q = q₀: after two full turns/);
  });

  test('a link value it cannot read is ignored and said so', async () => {
    const host = await mountIn(mountDoubleCover, { alpha: 'lots', axis: 'w' });
    const text = host.querySelector('.demo-description')!.textContent!;
    expect(text).toContain('alpha=lots was ignored');
    expect(text).toContain('axis=w was ignored');
  });

  test('dispose removes the demo from the page', async () => {
    const host = await mountIn(mountDoubleCover);
    disposeMounted();
    expect(host.children).toHaveLength(0);
  });
});

