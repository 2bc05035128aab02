/**
 * The meaningful colours for three.js scenes and canvas labels, the same values as the tokens in
 * src/ui/tokens.css (light theme; 3D scenes keep a light background in both themes). RGB = XYZ, and
 * one hue per interpolation method. See docs/style.md.
 */

/** A colour both as a CSS string (labels, SVG) and as a number (three.js materials). */
export interface PaletteColor {
  readonly css: string;
  readonly hex: number;
}

const color = (css: string): PaletteColor => ({ css, hex: parseInt(css.slice(1), 16) });

/** The axis colours: X red, Y green, Z blue (tokens --x, --y, --z). */
export const AXIS_COLOR = { x: color('#c62828'), y: color('#2e7d32'), z: color('#1565c0') } as const;

/** The interpolation methods' colours (tokens --lerp, --nlerp, --slerp). */
export const METHOD_COLOR = { lerp: color('#0f766e'), nlerp: color('#b45309'), slerp: color('#7c3aed') } as const;
