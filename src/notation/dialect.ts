/**
 * The engine dialect of the notation: numbers and names as they are pasted from engine code
 * (Unity, Unreal, three.js, glm, NumPy), for the playground's boxes and paste box. The tokenizer
 * maps each spelling onto a name of the notation, so the parser and the evaluator stay one.
 */
import { DEG_PER_RAD, RAD_PER_DEG } from '../math/index.ts';

/** Library prefixes that may stand before a constant or function name (`Mathf.PI`, `glm::radians`). */
const PREFIX = /^(?:THREE\.MathUtils|MathUtils|Mathf|Math|numpy|np|math|glm|std|FMath|UE)(?:\.|::)/;

/** Engine spellings of the notation's names. */
const NAMES: Readonly<Record<string, string>> = {
  PI: 'pi',
  M_PI: 'pi',
  UE_PI: 'pi',
  Pi: 'pi',
  Sqrt: 'sqrt',
  Sin: 'sin',
  Cos: 'cos',
  Tan: 'tan',
  deg2rad: 'radians',
  degToRad: 'radians',
  DegreesToRadians: 'radians',
  rad2deg: 'degrees',
  radToDeg: 'degrees',
  RadiansToDegrees: 'degrees',
};

/** Engine constants that are plain numbers (`90 * Mathf.Deg2Rad`). */
const NUMBERS: Readonly<Record<string, number>> = {
  tau: 2 * Math.PI,
  Deg2Rad: RAD_PER_DEG,
  DEG2RAD: RAD_PER_DEG,
  DEG2RAD_F: RAD_PER_DEG,
  Rad2Deg: DEG_PER_RAD,
  RAD2DEG: DEG_PER_RAD,
};

/** A dotted or `::` name as typed (`THREE.MathUtils.degToRad`), starting at `input[start]`. */
export const QUALIFIED_NAME = /[A-Za-z_][A-Za-z0-9_]*(?:(?:\.|::)[A-Za-z_][A-Za-z0-9_]*)*/y;

/** What an engine name means: a name of the notation, a number, or itself (unknown to the dialect). */
export function engineName(typed: string): { name: string } | { value: number } {
  const bare = typed.replace(PREFIX, '');
  if (Object.prototype.hasOwnProperty.call(NUMBERS, bare)) return { value: NUMBERS[bare] };
  if (Object.prototype.hasOwnProperty.call(NAMES, bare)) return { name: NAMES[bare] };
  return { name: bare };
}

/** True if `c` after a number is a C#/C++ literal suffix (`0.5f`, `90.0F`, `1.0d`) and not the start of a name. */
export function isLiteralSuffix(c: string | undefined, after: string | undefined): boolean {
  return c !== undefined && /[fFdD]/.test(c) && !(after !== undefined && /[A-Za-z0-9_]/.test(after));
}
