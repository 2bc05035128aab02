import { describe, expect, test } from 'vitest';
import { actionForKey, keyBelongsToTarget, modesFromQuery, neighbours, slideHash, targetSlide } from '../../../src/lecture/navigation';

const SLIDES = [40, 41, 43, 47, 74];

describe('deck navigation', () => {
  test('neighbours skip the numbers the deck does not have', () => {
    expect(neighbours(SLIDES, 43)).toEqual({ prev: 41, next: 47 });
    expect(neighbours(SLIDES, 40)).toEqual({ prev: undefined, next: 41 });
    expect(neighbours(SLIDES, 74)).toEqual({ prev: 47, next: undefined });
    expect(neighbours(SLIDES, 45)).toEqual({});
  });

  test('first/last go to the ends, and nowhere when already there', () => {
    expect(targetSlide(SLIDES, 47, 'first')).toBe(40);
    expect(targetSlide(SLIDES, 47, 'last')).toBe(74);
    expect(targetSlide(SLIDES, 40, 'first')).toBeUndefined();
    expect(targetSlide(SLIDES, 74, 'next')).toBeUndefined();
    expect(targetSlide(SLIDES, 40, 'prev')).toBeUndefined();
  });

  test('keys map like reveal.js', () => {
    expect(actionForKey({ key: 'ArrowRight' })).toBe('next');
    expect(actionForKey({ key: 'PageDown' })).toBe('next');
    expect(actionForKey({ key: ' ' })).toBe('next');
    expect(actionForKey({ key: ' ', shiftKey: true })).toBe('prev');
    expect(actionForKey({ key: 'ArrowLeft' })).toBe('prev');
    expect(actionForKey({ key: 'PageUp' })).toBe('prev');
    expect(actionForKey({ key: 'Home' })).toBe('first');
    expect(actionForKey({ key: 'End' })).toBe('last');
    expect(actionForKey({ key: 'o' })).toBe('overview');
    expect(actionForKey({ key: 'P' })).toBe('presenter');
    expect(actionForKey({ key: 'f' })).toBe('fullscreen');
    expect(actionForKey({ key: 'l' })).toBe('large');
    expect(actionForKey({ key: 'x' })).toBeUndefined();
  });

  test('browser shortcuts with Alt, Ctrl or Meta are left alone', () => {
    expect(actionForKey({ key: 'ArrowLeft', altKey: true })).toBeUndefined();
    expect(actionForKey({ key: 'p', ctrlKey: true })).toBeUndefined();
    expect(actionForKey({ key: 'ArrowRight', metaKey: true })).toBeUndefined();
  });

  test('keys typed in a field or a demo control belong to it, not to the deck', () => {
    const fake = (tag: string, inside: string | null = null, editable = false) => ({
      tagName: tag,
      isContentEditable: editable,
      getAttribute: () => null,
      closest: (sel: string) => (inside && sel.split(',').map((s) => s.trim()).includes(inside) ? {} : null),
    });
    expect(keyBelongsToTarget(fake('INPUT', 'input'))).toBe(true);
    expect(keyBelongsToTarget(fake('TEXTAREA', 'textarea'))).toBe(true);
    expect(keyBelongsToTarget(fake('DIV', 'rotation-demo'))).toBe(true);
    expect(keyBelongsToTarget(fake('DIV', '[role="slider"]'))).toBe(true);
    expect(keyBelongsToTarget(fake('DIV', null, true))).toBe(true);
    expect(keyBelongsToTarget(fake('BUTTON'))).toBe(false);
    expect(keyBelongsToTarget(null)).toBe(false);
  });

  test('modes come from the query and go back into hashes', () => {
    expect(modesFromQuery({ presenter: '' })).toEqual({ presenter: true, print: false, large: false });
    expect(modesFromQuery({ print: '1', large: 'false' })).toEqual({ presenter: false, print: true, large: false });
    expect(slideHash(47)).toBe('#/slide/47');
    expect(slideHash(47, { presenter: true, large: true })).toBe('#/slide/47?presenter&large');
    expect(slideHash(40, { print: true })).toBe('#/slide/40?print');
  });
});
