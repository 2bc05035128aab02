import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { EULER_SEQUENCES, Quaternion, type EulerSequence } from '../../../../src/math';
import {
  ENGINE_IDS,
  detectEngine,
  engineView,
  fromUnity,
  fromUnityEuler,
  fromUnreal,
  fromUnrealRotator,
  glRotateArgs,
  openglMatrix4,
  readEngineText,
  toUnity,
  toUnreal,
  unityEuler,
  unrealRotator,
  unrealRotatorToFQuat,
  wrap360,
  type EngineId,
} from '../../../../src/demos/playground/engines';
import { RUNS, rotation } from './arbitraries';

const S = Math.SQRT1_2;
const DEG = Math.PI / 180;

// The three hand-checked rotations, in our right-handed Y-up frame (pilot looks along −Z, +X right):
// - LEFT: a 90° turn to the left = +90° about +Y (DESIGN.md) = cos45° + sin45° j = (0, √½, 0, √½).
// - TURNABOUT: 180° about +Y = j = (0, 1, 0, 0) (slide 59).
// - PITCH_UP: nose up 90°: the nose (0, 0, −1) must go to (0, 1, 0). Rx(+90°) maps (0, 0, −1) to
//   (0, sin 90°, −cos 90°) = (0, 1, 0), so +90° about +X: (√½, 0, 0, √½).
const LEFT = new Quaternion(0, S, 0, S);
const TURNABOUT = new Quaternion(0, 1, 0, 0);
const PITCH_UP = new Quaternion(S, 0, 0, S);

function read(engine: EngineId | 'auto', text: string): Quaternion {
  const r = readEngineText(engine, text);
  if (!r.ok) throw new Error(`could not read ${JSON.stringify(text)}: ${r.message}`);
  return r.q;
}

function opts(seq: EulerSequence = 'XYZ', digits = 4) {
  return { seq, digits };
}

test('the three hand-checked rotations do what their names say', () => {
  expect(LEFT.rotate({ x: 0, y: 0, z: -1 })).toEqualVec3({ x: -1, y: 0, z: 0 }, 1e-15); // nose turns to −X = left
  expect(TURNABOUT.rotate({ x: 0, y: 0, z: -1 })).toEqualVec3({ x: 0, y: 0, z: 1 }, 1e-15);
  expect(PITCH_UP.rotate({ x: 0, y: 0, z: -1 })).toEqualVec3({ x: 0, y: 1, z: 0 }, 1e-15);
});

describe('three.js (right-handed, Y up: the same quaternion)', () => {
  // Euler 'XYZ' = Rx·Ry·Rz. LEFT is Ry(90°): (0, π/2, 0). PITCH_UP is Rx(90°): (π/2, 0, 0).
  // TURNABOUT: the middle angle is in [−90°, 90°], so 180° about Y is written Rx(180°)·Ry(0)·Rz(180°):
  // Rx(π)·Rz(π) = diag(1,−1,−1)·diag(−1,−1,1) = diag(−1, 1, −1) = Ry(π). ✓
  test('prints and builds them', () => {
    const v = engineView('three', LEFT, opts());
    expect(v.code[0]!.text).toBe('object.quaternion.set(0, 0.7071, 0, 0.7071);');
    expect(v.code[1]!.text).toBe("object.rotation.set(0, 1.5708, 0, 'XYZ');");
    expect(engineView('three', PITCH_UP, opts()).code[1]!.text).toBe("object.rotation.set(1.5708, 0, 0, 'XYZ');");
    expect(engineView('three', TURNABOUT, opts()).code[1]!.text).toBe("object.rotation.set(3.1416, 0, 3.1416, 'XYZ');");
  });
  test('reads them back', () => {
    expect(read('three', 'object.quaternion.set(0, 0.7071068, 0, 0.7071068);')).toEqualRotation(LEFT, 1e-7);
    expect(read('three', "new THREE.Euler(0, Math.PI / 2, 0, 'XYZ')")).toEqualRotation(LEFT, 1e-15);
    expect(read('three', "object.rotation.set(Math.PI / 2, 0, 0, 'XYZ')")).toEqualRotation(PITCH_UP, 1e-15);
    expect(read('three', 'q.setFromAxisAngle(new THREE.Vector3(0, 1, 0), Math.PI)')).toEqualRotation(TURNABOUT, 1e-15);
    expect(read('three', 'Quaternion {isQuaternion: true, _x: 0, _y: 1, _z: 0, _w: 0}')).toEqualRotation(TURNABOUT);
  });
  test("an Euler order's angles are taken per axis: Euler(x, y, z, 'YXZ') means Ry(y)·Rx(x)·Rz(z)", () => {
    const q = read('three', "new THREE.Euler(0.1, 0.2, 0.3, 'YXZ')");
    expect(q).toEqualRotation(Quaternion.fromEuler([0.2, 0.1, 0.3], 'YXZ'), 1e-15);
  });
});

describe('Unity (left-handed, Y up, Z forward: Z mirrored)', () => {
  // Mirroring Z maps (x, y, z, w) to (−x, −y, z, w) (see engines.ts). So:
  // LEFT → (0, −√½, 0, √½). Unity's positive Y turn is clockwise seen from above (left-handed), i.e.
  //   to the right, so a left turn is Quaternion.Euler(0, −90, 0) = (0, sin(−45°), 0, cos(−45°)). ✓
  //   eulerAngles (0–360) prints (0.00, 270.00, 0.00).
  // TURNABOUT → (0, −1, 0, 0) = −(0, 1, 0, 0): Euler(0, 180, 0).
  // PITCH_UP → (−√½, 0, 0, √½) = Quaternion.Euler(−90, 0, 0): Unity's positive X turn tips the
  //   forward +Z down (left-handed), so nose up is x = −90, printed as 270.
  test('our → Unity quaternions', () => {
    expect(toUnity(LEFT)).toEqualQuaternion(new Quaternion(0, -S, 0, S));
    expect(toUnity(TURNABOUT)).toEqualRotation(new Quaternion(0, 1, 0, 0));
    expect(toUnity(PITCH_UP)).toEqualQuaternion(new Quaternion(-S, 0, 0, S));
  });
  test('Euler angles, as Quaternion.Euler takes them and eulerAngles prints them', () => {
    expect(unityEuler(LEFT).map((v) => +v.toFixed(9))).toEqual([0, -90, 0]);
    expect(unityEuler(TURNABOUT).map((v) => +wrap360(v).toFixed(9))).toEqual([0, 180, 0]);
    expect(unityEuler(PITCH_UP).map((v) => +v.toFixed(9))).toEqual([-90, 0, 0]);
    const v = engineView('unity', LEFT, opts());
    expect(v.code[0]!.text).toBe('transform.rotation = new Quaternion(0, -0.7071f, 0, 0.7071f);');
    expect(v.code[1]!.text).toBe('transform.rotation = Quaternion.Euler(0, -90, 0);');
    expect(v.stores[0]!.text).toBe('(0.00000, -0.70711, 0.00000, 0.70711)');
    expect(v.stores[1]!.text).toBe('(0.00, 270.00, 0.00)');
    expect(engineView('unity', PITCH_UP, opts()).stores[1]!.text).toBe('(270.00, 0.00, 0.00)');
  });
  test('Unity → ours, from every form', () => {
    expect(fromUnityEuler(0, -90, 0)).toEqualRotation(LEFT, 1e-15);
    expect(fromUnityEuler(0, 180, 0)).toEqualRotation(TURNABOUT, 1e-15);
    expect(fromUnityEuler(-90, 0, 0)).toEqualRotation(PITCH_UP, 1e-15);
    expect(fromUnity(new Quaternion(0, -S, 0, S))).toEqualRotation(LEFT);
    expect(read('unity', 'transform.rotation = Quaternion.Euler(0, -90, 0);')).toEqualRotation(LEFT, 1e-15);
    expect(read('unity', 'Quaternion.Euler(new Vector3(270f, 0f, 0f))')).toEqualRotation(PITCH_UP, 1e-15);
    expect(read('unity', 'new Quaternion(0f, -1f, 0f, 0f)')).toEqualRotation(TURNABOUT);
    expect(read('unity', 'Quaternion.AngleAxis(-90f, Vector3.up)')).toEqualRotation(LEFT, 1e-15);
    expect(read('unity', '(0.00000, -0.70711, 0.00000, 0.70711)')).toEqualRotation(LEFT, 1e-5);
    expect(read('unity', '(0.00, 270.00, 0.00)')).toEqualRotation(LEFT, 1e-12);
  });
  test('Quaternion.Euler(x, y, z) applies z, then x, then y about the fixed axes', () => {
    // A point on Unity's +X with Euler(0, 90, 90): z first takes +X to +Y (z turn), then y leaves +Y alone.
    // If y were applied first, +X would go to Unity −Z (left-handed +90° about Y: X → −Z), then z would leave it.
    const ours = fromUnityEuler(0, 90, 90);
    const unityPoint = toUnity(ours).rotate({ x: 1, y: 0, z: 0 }); // Unity coordinates, same algebra
    expect(unityPoint).toEqualVec3({ x: 0, y: 1, z: 0 }, 1e-15);
  });
});

describe('Unreal (left-handed, Z up, X forward)', () => {
  // Axes: Unreal X (forward) = our −Z, Y (right) = our +X, Z (up) = our +Y, a reflection, so
  // (x, y, z, w) → (X, Y, Z, W) = (z, −x, −y, w) (engines.ts). Then:
  // LEFT → (0, 0, −√½, √½): yaw −90° (Unreal's positive yaw turns right). FRotator(0, −90, 0).
  // TURNABOUT → (0, 0, −1, 0): yaw 180°. FRotator(0, 180, 0).
  // PITCH_UP → (0, −√½, 0, √½): FRotator::Quaternion() of pitch 90 gives Y = −sin 45° (see below). FRotator(90, 0, 0).
  test('our → Unreal FQuat and FRotator', () => {
    expect(toUnreal(LEFT)).toEqualQuaternion(new Quaternion(0, 0, -S, S));
    expect(toUnreal(TURNABOUT)).toEqualQuaternion(new Quaternion(0, 0, -1, 0));
    expect(toUnreal(PITCH_UP)).toEqualQuaternion(new Quaternion(0, -S, 0, S));
    const r = (q: Quaternion) => Object.values(unrealRotator(q)).map((v) => +v.toFixed(9));
    expect(r(LEFT)).toEqual([0, -90, 0]);
    expect(r(TURNABOUT)).toEqual([0, 180, 0]);
    expect(r(PITCH_UP)).toEqual([90, 0, 0]);
    const v = engineView('unreal', LEFT, opts());
    expect(v.code[0]!.text).toBe('const FQuat Rotation(0.0, 0.0, -0.7071, 0.7071);');
    expect(v.code[1]!.text).toBe('Actor->SetActorRotation(FRotator(0.0, -90.0, 0.0));');
    expect(v.stores[0]!.text).toBe('X=0.000000000 Y=0.000000000 Z=-0.707106781 W=0.707106781');
    expect(v.stores[1]!.text).toBe('P=0.000000 Y=-90.000000 R=0.000000');
  });
  test('FRotator → FQuat agrees with Unreal\'s own formula (Rotator.cpp) for random angles', () => {
    // FRotator::Quaternion(): S/C = sin/cos of half the angles.
    const unreal = (p: number, y: number, r: number) => {
      const [SP, CP, SY, CY, SR, CR] = [Math.sin((p * DEG) / 2), Math.cos((p * DEG) / 2), Math.sin((y * DEG) / 2), Math.cos((y * DEG) / 2), Math.sin((r * DEG) / 2), Math.cos((r * DEG) / 2)];
      return new Quaternion(CR * SP * SY - SR * CP * CY, -CR * SP * CY - SR * CP * SY, CR * CP * SY - SR * SP * CY, CR * CP * CY + SR * SP * SY);
    };
    const deg = fc.double({ min: -180, max: 180, noNaN: true });
    fc.assert(
      fc.property(deg, deg, deg, (p, y, r) => {
        expect(unrealRotatorToFQuat(p, y, r)).toEqualQuaternion(unreal(p, y, r), 1e-15);
      }),
      { numRuns: RUNS },
    );
  });
  test('Unreal → ours, from every form', () => {
    expect(fromUnrealRotator(0, -90, 0)).toEqualRotation(LEFT, 1e-15);
    expect(fromUnrealRotator(0, 180, 0)).toEqualRotation(TURNABOUT, 1e-15);
    expect(fromUnrealRotator(90, 0, 0)).toEqualRotation(PITCH_UP, 1e-15);
    expect(fromUnreal(new Quaternion(0, -S, 0, S))).toEqualRotation(PITCH_UP);
    expect(read('unreal', 'SetActorRotation(FRotator(0.f, -90.f, 0.f));')).toEqualRotation(LEFT, 1e-15);
    expect(read('unreal', 'const FQuat Rotation(0.0, 0.0, -1.0, 0.0);')).toEqualRotation(TURNABOUT);
    expect(read('unreal', 'P=90.000000 Y=0.000000 R=0.000000')).toEqualRotation(PITCH_UP, 1e-15);
    expect(read('unreal', 'X=0.000000000 Y=0.000000000 Z=-0.707106781 W=0.707106781')).toEqualRotation(LEFT, 1e-9);
    expect(read('unreal', 'FRotator::MakeFromEuler(FVector(0, 0, -90))')).toEqualRotation(LEFT, 1e-15);
    expect(read('unreal', 'FQuat(FVector(0, 0, 1), -PI / 2)')).toEqualRotation(LEFT, 1e-15);
  });
  test('positive Unreal roll lowers the right wing', () => {
    // Our right wing is +X; roll 90° must send it down (−Y).
    expect(fromUnrealRotator(0, 0, 90).rotate({ x: 1, y: 0, z: 0 })).toEqualVec3({ x: 0, y: -1, z: 0 }, 1e-15);
  });
});

describe('OpenGL (right-handed, Y up; degrees; column-major)', () => {
  // glRotatef(90, 0, 1, 0): LEFT. Its matrix columns: X → (0, 0, −1), Y → (0, 1, 0), Z → (1, 0, 0),
  // so column-major: [0,0,−1,0, 0,1,0,0, 1,0,0,0, 0,0,0,1].
  // TURNABOUT: glRotatef(180, 0, 1, 0), columns (−1,0,0), (0,1,0), (0,0,−1).
  // PITCH_UP: glRotatef(90, 1, 0, 0), columns X, (0,0,1), (0,−1,0).
  test('our → glRotatef and the column-major matrix', () => {
    expect(Object.values(glRotateArgs(LEFT)).map((v) => +v.toFixed(9))).toEqual([90, 0, 1, 0]);
    expect(Object.values(glRotateArgs(TURNABOUT)).map((v) => +v.toFixed(9))).toEqual([180, 0, 1, 0]);
    expect(Object.values(glRotateArgs(PITCH_UP)).map((v) => +v.toFixed(9))).toEqual([90, 1, 0, 0]);
    const clean = (a: number[]) => a.map((v) => +v.toFixed(12) + 0);
    expect(clean(openglMatrix4(LEFT))).toEqual([0, 0, -1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1]);
    expect(clean(openglMatrix4(TURNABOUT))).toEqual([-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1]);
    expect(clean(openglMatrix4(PITCH_UP))).toEqual([1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1]);
    expect(engineView('opengl', LEFT, opts()).code[0]!.text).toBe('glRotatef(90.0f, 0.0f, 1.0f, 0.0f);');
  });
  test('OpenGL → ours', () => {
    expect(read('opengl', 'glRotatef(90.0f, 0.0f, 1.0f, 0.0f);')).toEqualRotation(LEFT, 1e-15);
    expect(read('opengl', 'glRotated(180, 0, 2, 0)')).toEqualRotation(TURNABOUT, 1e-15);
    expect(read('opengl', '{ 1, 0, 0, 0,  0, 0, 1, 0,  0, -1, 0, 0,  0, 0, 0, 1 }')).toEqualRotation(PITCH_UP, 1e-15);
    expect(read('opengl', 'const GLfloat m[9] = { 0.0f, 0.0f, -1.0f, 0.0f, 1.0f, 0.0f, 1.0f, 0.0f, 0.0f };')).toEqualRotation(LEFT, 1e-15);
  });
  test('a translation is ignored with a note; a projective or scaled matrix is rejected', () => {
    const r = readEngineText('opengl', '1 0 0 0 0 1 0 0 0 0 1 0 5 6 7 1');
    expect(r.ok && r.read).toMatch(/translation .* ignored/);
    const p = readEngineText('opengl', '1 0 0 0 0 1 0 0 0 0 1 1 0 0 0 1');
    expect(!p.ok && p.message).toMatch(/projective part/);
    const s = readEngineText('opengl', '2 0 0 0 1 0 0 0 1');
    expect(!s.ok && s.message).toMatch(/Column X .* length 2/);
  });
});

describe('glTF (x, y, z, w; right-handed Y up)', () => {
  // Same axes as ours: the node "rotation" is our quaternion.
  test('both directions', () => {
    expect(engineView('gltf', LEFT, opts()).stores[0]!.text).toBe('"rotation": [0, 0.7071, 0, 0.7071]');
    expect(engineView('gltf', TURNABOUT, opts()).stores[0]!.text).toBe('"rotation": [0, 1, 0, 0]');
    expect(engineView('gltf', PITCH_UP, opts()).code[0]!.text).toBe('{ "name": "model", "rotation": [0.7071, 0, 0, 0.7071] }');
    expect(read('gltf', '"rotation": [0, 0.7071068, 0, 0.7071068]')).toEqualRotation(LEFT, 1e-7);
    expect(read('gltf', '"rotation": [0, 1, 0, 0]')).toEqualRotation(TURNABOUT);
    expect(read('gltf', '{ "name": "model", "rotation": [0.7071068, 0, 0, 0.7071068] }')).toEqualRotation(PITCH_UP, 1e-7);
    expect(read('gltf', '{ "matrix": [0,0,-1,0, 0,1,0,0, 1,0,0,0, 0,0,0,1] }')).toEqualRotation(LEFT, 1e-15);
  });
});

describe('w-first libraries (Eigen, SciPy scalar_first, glm)', () => {
  // Same axes; only the order changes: LEFT is (w, x, y, z) = (√½, 0, √½, 0), TURNABOUT (0, 0, 1, 0),
  // PITCH_UP (√½, √½, 0, 0).
  test('prints w first', () => {
    const v = engineView('wfirst', LEFT, opts());
    expect(v.code[0]!.text).toBe('Eigen::Quaterniond q(0.7071, 0.0, 0.7071, 0.0);');
    expect(v.code[1]!.text).toBe('Rotation.from_quat([0.7071, 0, 0.7071, 0], scalar_first=True)');
    expect(engineView('wfirst', TURNABOUT, opts()).stores[0]!.text).toBe('array([0, 0, 1, 0])');
    expect(engineView('wfirst', PITCH_UP, opts()).code[2]!.text).toBe("Rotation.from_euler('XYZ', [90, 0, 0], degrees=True)");
  });
  test('reads w first, and SciPy without scalar_first as w last', () => {
    expect(read('wfirst', 'Eigen::Quaterniond q(0.7071068, 0.0, 0.7071068, 0.0);')).toEqualRotation(LEFT, 1e-7);
    expect(read('wfirst', 'glm::quat(0, 0, 1, 0)')).toEqualRotation(TURNABOUT);
    expect(read('wfirst', 'R.from_quat([0.7071068, 0.7071068, 0, 0], scalar_first=True)')).toEqualRotation(PITCH_UP, 1e-7);
    expect(read('wfirst', 'R.from_quat([0, 0.7071068, 0, 0.7071068])')).toEqualRotation(LEFT, 1e-7);
    expect(read('wfirst', "Rotation.from_euler('xyz', [90, 0, 0], degrees=True)")).toEqualRotation(PITCH_UP, 1e-15);
    expect(read('wfirst', '[0, 0, 1, 0]')).toEqualRotation(TURNABOUT);
  });
});

describe('every line the panel shows reads back to the same rotation (random rotations, all engines)', () => {
  // Printed forms with fixed decimals lose precision: Unity's F5 and F2, Unreal's %f.
  const tolerance: Record<string, number> = { 'transform.eulerAngles (degrees, 0–360)': 2e-4, 'Debug.Log(transform.rotation) (x, y, z, w)': 2e-5, 'FRotator::ToString() (degrees)': 1e-7 };
  test.each(ENGINE_IDS.map((id) => [id]))('%s', (id) => {
    fc.assert(
      fc.property(rotation, fc.constantFrom(...EULER_SEQUENCES), (q, seq) => {
        const v = engineView(id, q, opts(seq, 8));
        for (const snippet of [...v.stores, ...v.code]) {
          // Eigen's coeffs() prints x, y, z, w: pasted as bare numbers into the w-first reader it would be
          // misread, which is the very trap the label warns about; it is not a form to paste back.
          if (snippet.label.startsWith('Eigen q.coeffs()')) continue;
          const eps = tolerance[snippet.label] ?? 5e-8;
          const r = readEngineText(id, snippet.text);
          expect(r.ok, `${id} "${snippet.text}": ${r.ok ? '' : r.message}`).toBe(true);
          if (!r.ok) return;
          // Unity's eulerAngles at 2 decimals: compare the rotations by angle instead of components.
          expect(r.q.angleTo(q), `${id} "${snippet.text}"`).toBeLessThan(eps * 10);
          if (detectEngine(snippet.text) !== null && id !== 'gltf') {
            const auto = readEngineText('auto', snippet.text);
            expect(auto.ok && auto.q.angleTo(q), `auto-detect of "${snippet.text}"`).toBeLessThan(eps * 10);
          }
        }
      }),
      { numRuns: 60 },
    );
  });
});

describe('paste errors say what is wrong', () => {
  test.each([
    ['auto', '0, 0.7071, 0, 0.7071', /Bare numbers do not say where they come from/],
    ['auto', 'hello', /does not look like any engine form/],
    ['auto', '   ', /Paste a line/],
    ['unreal', 'FRotator(0, 90)', /FRotator takes 3 numbers \(Pitch, Yaw, Roll\); found 2/],
    ['unreal', 'FQuat(0, 0, 0, 0)', /zero quaternion/],
    ['unity', 'Quaternion.Euler(0, abc, 0)', /Quaternion.Euler, y: "abc" is not a number/],
    ['unity', 'Quaternion.Euler(0, 90, 0', /a "\)" is missing/],
    ['opengl', 'glRotatef(90, 0, 0, 0)', /zero vector as axis/],
    ['opengl', '1 2 3', /9 \(3×3\) or 16 \(4×4\) numbers; found 3/],
    ['gltf', '{ "rotation": [0, 1, 0] }', /"rotation" must be 4 numbers/],
    ['gltf', '{ "scale": [1, 1, 1] }', /neither "rotation" nor "matrix"/],
    ['wfirst', "Rotation.from_euler('xyzz', [1, 2, 3])", /not one of the 24 sequences/],
    ['three', "new THREE.Euler(0, 1, 0, 'XYX')", /not a three.js Euler order/],
  ] as const)('%s: %s', (engine, text, message) => {
    const r = readEngineText(engine, text);
    expect(r.ok).toBe(false);
    expect(!r.ok && r.message).toMatch(message);
  });
});

test('three.js gets the matching Euler order, or a note when it has none', () => {
  const q = Quaternion.fromEuler([0.1, 0.2, 0.3], 'zyx');
  const v = engineView('three', q, opts('zyx', 6));
  // Extrinsic 'zyx' [a, b, c] = Rx(c)·Ry(b)·Rz(a) = three.js 'XYZ' with x = c, y = b, z = a.
  expect(v.code[1]!.text).toBe("object.rotation.set(0.3, 0.2, 0.1, 'XYZ');");
  expect(v.note).toMatch(/Extrinsic 'zyx' is three.js's intrinsic 'XYZ'/);
  expect(engineView('three', q, opts('ZXZ')).note).toMatch(/no proper Euler orders/);
});
