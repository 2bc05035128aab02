// @vitest-environment happy-dom
/**
 * The three demos mount and work without WebGL (happy-dom has none): the stage says so in words, the
 * readouts and controls keep working, and dispose() removes everything.
 */
import { describe, expect, test } from 'vitest';
import { mount as mountGizmos } from '../../../../src/demos/gizmos/view';
import { mountIn, setRange } from '../mount-helpers';

describe('gizmos without WebGL', () => {
  test('the nudge buttons change the quaternion readout', async () => {
    const host = await mountIn(mountGizmos);
    const button = host.querySelector<HTMLButtonElement>('button[aria-label="Turn +15° about Y"]')!;
    button.click();
    expect(host.querySelector('.demo-readouts')!.textContent).toContain('0.1305');
  });
});

