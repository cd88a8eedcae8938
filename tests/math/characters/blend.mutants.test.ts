/**
 * Blend shapes: the behaviour the first suite (blend.test.ts) left unchecked — the `out` buffers
 * the blends write into, every input check and its boundary, the lists of names in messages, the
 * size limits, and the exact values a track gives at its keys.
 *
 * Expected values come from hand computation or the direct formula N + Σ wᵢ (Tᵢ − N) written
 * here; messages are matched whole (anchored), so a message that loses a part, or a check that
 * falls through to a later one, is seen.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { assertWeights, createBlendShapes, createWeightTrack, expandWeights, MAX_BLEND_VALUES, MAX_SHAPES, recipeShape, weightVector, type WeightKey } from '../../../src/math/characters/blend.ts';
import { MAX_COORDINATE } from '../../../src/math/shared/validate.ts';
import * as arb from '../../support/arbitraries.ts';

/** A regular expression matching exactly `message`, start to end. */
const exactly = (message: string): RegExp => new RegExp(`^${message.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}$`);

/**
 * An array of `length` with no entries at all (holes only). Made long first and then cut back,
 * so that V8 keeps it as a dictionary: setting a length of up to 2^25 directly would allocate and
 * fill a backing store of that many holes (a quarter of a gigabyte at 2^25).
 */
const holes = (length: number): unknown[] => {
  const a: unknown[] = [];
  a.length = 2 ** 26;
  a.length = length;
  return a;
};

// A one-point 2D "face": the neutral at the origin and two key shapes, dyadic so sums are exact.
const neutral = [0, 0];
const right = [2, 0];
const up = [0, 4];
const set = createBlendShapes(neutral, [right, up], ['right', 'up']);

describe('evaluateInto writes only the shape’s coordinates into the caller’s buffer', () => {
  it('a plain array longer than the shape keeps its extra entries and its length', () => {
    const out = [9, 9, 9, 9];
    // N + 0.5 (T₀ − N) + 0.25 (T₁ − N) = (0, 0) + (1, 0) + (0, 1).
    expect(set.evaluateInto([0.5, 0.25], out)).toBe(out);
    expect(out).toEqual([1, 1, 9, 9]);
  });

  it('an array exactly as long as the shape is not lengthened', () => {
    const out = [9, 9];
    set.evaluateInto([1, 1], out);
    expect(out).toEqual([2, 4]);
    expect(out.length).toBe(2);
  });

  it('a Float64Array longer than the shape keeps its tail', () => {
    const out = new Float64Array([9, 9, 9]);
    set.evaluateInto([-0.5, 0.5], out);
    expect(Array.from(out)).toEqual([-1, 2, 9]);
  });

  it('a reused buffer holds only the latest blend, whatever was in it (fast-check)', () => {
    fc.assert(
      fc.property(
        fc.array(arb.coordinate(10), { minLength: 3, maxLength: 3 }),
        fc.array(fc.array(arb.coordinate(10), { minLength: 3, maxLength: 3 }), { minLength: 2, maxLength: 2 }),
        fc.array(arb.coordinate(2), { minLength: 2, maxLength: 2 }),
        fc.array(arb.coordinate(100), { minLength: 5, maxLength: 5 }),
        (n, targets, w, before) => {
          const out = [...before];
          createBlendShapes(n, targets).evaluateInto(w, out);
          // The direct formula, term by term in the same order: N + w₀ (T₀ − N) + w₁ (T₁ − N).
          const expected = n.map((x, j) => x + w[0]! * (targets[0]![j]! - x) + w[1]! * (targets[1]![j]! - x));
          for (let j = 0; j < 3; j++) expect(out[j]).toBeCloseTo(expected[j]!, 9);
          expect(out.slice(3)).toEqual(before.slice(3));
        },
      ),
    );
  });

  it('holes in the part it writes are filled; a hole past it is refused by index', () => {
    const sparse = holes(2) as number[];
    expect(set.evaluateInto([0.5, 0.5], sparse)).toEqual([1, 2]);
    const gap = [9, 9, 9];
    gap[4] = 9; // index 3 is a hole
    expect(() => set.evaluateInto([0, 0], gap)).toThrow(RangeError);
    expect(() => set.evaluateInto([0, 0], gap)).toThrow(exactly('out has a hole at index 3; give a dense array'));
  });

  it('a plain array longer than 2^25 is refused for its length; one of exactly 2^25 is checked for holes instead', () => {
    expect(() => set.evaluateInto([0, 0], holes(MAX_BLEND_VALUES + 1) as number[])).toThrow(exactly('out must be an array of at most 33554432 entries, got 33554433'));
    expect(() => set.evaluateInto([0, 0], holes(MAX_BLEND_VALUES) as number[])).toThrow(exactly('out has a hole at index 2; give a dense array'));
  });

  it('a typed array has no length limit: a Float32Array of 2^25 + 1 entries is written at its start', () => {
    const out = new Float32Array(MAX_BLEND_VALUES + 1);
    expect(set.evaluateInto([1, 0.5], out)).toBe(out);
    expect([out[0], out[1], out[2], out[MAX_BLEND_VALUES]]).toEqual([2, 2, 0, 0]);
  });

  it('refuses an out that is neither a Float64Array, a Float32Array nor an array, naming what it got', () => {
    expect(() => set.evaluateInto([0, 0], new Int32Array(2) as unknown as number[])).toThrow(TypeError);
    expect(() => set.evaluateInto([0, 0], new Int32Array(2) as unknown as number[])).toThrow(exactly('out must be a Float64Array, a Float32Array or an array, got a Int32Array'));
    expect(() => set.evaluateInto([0, 0], null as unknown as number[])).toThrow(exactly('out must be a Float64Array, a Float32Array or an array, got null'));
  });
});

describe('a blend that overflows its out buffer is refused', () => {
  // T₀ − N = (0, 1): only coordinate 1 grows with the weight.
  const lift = createBlendShapes([0, 0], [[0, 1]]);

  it('past ±3.4e38 a Float32Array coordinate is Infinity: refused naming the weights and the coordinate', () => {
    expect(() => lift.evaluateInto([1e39], new Float32Array(2))).toThrow(RangeError);
    expect(() => lift.evaluateInto([1e39], new Float32Array(2))).toThrow(exactly('weights blend coordinate 1 past the largest number (Infinity); use smaller weights'));
    expect(() => lift.evaluateInto([-1e39], new Float32Array(2))).toThrow(exactly('weights blend coordinate 1 past the largest number (-Infinity); use smaller weights'));
  });

  it('just inside the float32 range the blend is kept, rounded to float32', () => {
    const out = lift.evaluateInto([3e38], new Float32Array(2));
    expect(Array.from(out)).toEqual([0, Math.fround(3e38)]);
  });

  it('the same weight into a Float64Array is an ordinary blend', () => {
    expect(Array.from(lift.evaluateInto([1e39], new Float64Array(2)))).toEqual([0, 1e39]);
  });
});

describe('a weight of exactly 0 adds nothing, down to the sign of a zero', () => {
  it('with every weight 0 the blend is the neutral shape bit for bit, −0 included', () => {
    const signed = createBlendShapes([-0, 1], [[1, 1]]);
    const out = signed.evaluate([0]);
    expect(Object.is(out[0], -0)).toBe(true);
    expect(out[1]).toBe(1);
  });

  it('an expression at weight 0 leaves the direct intensities as given, −0 included', () => {
    const out = expandWeights([[1, 2]], [0], [-0, 0.5]);
    expect(Object.is(out[0], -0)).toBe(true);
    expect(out[1]).toBe(0.5);
  });
});

describe('weights are not clamped: outside [0, 1] they extrapolate', () => {
  it('1.5 of a key shape goes half again past it, −0.5 goes the other way (hand-computed)', () => {
    expect(Array.from(set.evaluate([1.5, 0]))).toEqual([3, 0]);
    expect(Array.from(set.evaluate([-0.5, -0.25]))).toEqual([-1, -1]);
  });

  it('weights of magnitude up to 2^500 are accepted; beyond, refused by name', () => {
    const huge = 2 ** 500;
    expect(Array.from(set.evaluate([huge, 0]))).toEqual([2 * huge, 0]);
    expect(() => set.evaluate([huge * (1 + 2 ** -52), 0])).toThrow(/^weights\[0\] must be at most 3\.27e\+150 in magnitude \(larger values overflow\), got /);
  });
});

describe('parameter names in assertWeights', () => {
  it('defaults to "weights" in its messages and accepts good weights', () => {
    expect(() => assertWeights([0.5, -2], 2)).not.toThrow();
    expect(() => assertWeights([0.5, Number.NaN], 2)).toThrow(exactly('weights[1] must be a finite number, got NaN'));
  });

  it('refuses a count that is not a finite number, naming count', () => {
    expect(() => assertWeights([], Number.NaN)).toThrow(RangeError);
    expect(() => assertWeights([], Number.NaN)).toThrow(exactly('count must be a finite number, got NaN'));
    expect(() => assertWeights([], '1' as unknown as number)).toThrow(exactly('count must be a number, got "1"'));
  });

  it('accepts a parameter path of up to 100 characters', () => {
    for (const name of ['w', 'keys[2].weights', '$x_1', 'a'.repeat(100)]) expect(() => assertWeights([1], 1, name), name).not.toThrow();
    expect(() => assertWeights([Number.NaN], 1, 'keys[2].weights')).toThrow(exactly('keys[2].weights[0] must be a finite number, got NaN'));
  });

  it('refuses a name that is not a parameter path: not a string, a bad first or last character, a space, over 100 characters', () => {
    const bad: [unknown, string][] = [
      [['w'], 'an array of length 1'],
      [5, '5'],
      ['1st', '"1st"'],
      ['w!', '"w!"'],
      ['a b', '"a b"'],
      ['a'.repeat(101), `"${'a'.repeat(20)}…"`],
    ];
    for (const [name, shown] of bad) {
      expect(() => assertWeights([1], 1, name as string), String(name)).toThrow(TypeError);
      expect(() => assertWeights([1], 1, name as string), String(name)).toThrow(exactly(`name must be the parameter's name, got ${shown}`));
    }
  });
});

describe('messages list the key shapes, never thousands and never a huge name', () => {
  const named = (n: number) => Array.from({ length: n }, (_, i) => `au${i + 1}`);
  const first12 = named(12).join(', ');
  const shapesOf = (names: string[]) => createBlendShapes([0], names.map(() => [1]), names);

  it('up to 12 names are all listed', () => {
    expect(() => shapesOf(named(12)).indexOf('au99')).toThrow(RangeError);
    expect(() => shapesOf(named(12)).indexOf('au99')).toThrow(exactly(`name "au99" is not a key shape; the shapes are ${first12}`));
  });

  it('past 12, the first 12 and how many more', () => {
    expect(() => shapesOf(named(13)).indexOf('au99')).toThrow(exactly(`name "au99" is not a key shape; the shapes are ${first12} and 1 more`));
    expect(() => shapesOf(named(14)).indexOf('au99')).toThrow(exactly(`name "au99" is not a key shape; the shapes are ${first12} and 2 more`));
  });

  it('a name of 40 characters is listed as it is; one of 41 is cut to 20 and quoted', () => {
    const n40 = 'b'.repeat(40);
    const n41 = 'c'.repeat(41);
    expect(() => shapesOf([n40, n41]).indexOf('x')).toThrow(exactly(`name "x" is not a key shape; the shapes are ${n40}, "${'c'.repeat(20)}…"`));
  });

  it('weightVector lists names that are not strings by what they are', () => {
    const names = [null, ['x'], 'b'] as unknown as string[];
    expect(() => weightVector(names, { c: 1 })).toThrow(RangeError);
    expect(() => weightVector(names, { c: 1 })).toThrow(exactly('weights.c is not a key shape; the shapes are null, an array of length 1, b'));
  });

  it('indexOf refuses a name that is not a string with a TypeError', () => {
    expect(() => set.indexOf(5 as unknown as string)).toThrow(TypeError);
    expect(() => set.indexOf(5 as unknown as string)).toThrow(exactly('name must be a string, got 5'));
    expect(set.indexOf('up')).toBe(1);
  });
});

describe('weightVector input checks', () => {
  it('holds at most 10,000 names: 10,000 are accepted, 10,001 refused', () => {
    const names = Array.from({ length: MAX_SHAPES }, (_, i) => `s${i}`);
    const w = weightVector(names, { s9999: 2 });
    expect(w.length).toBe(10_000);
    expect(w[9999]).toBe(2);
    expect(w.slice(0, 9999).every((x) => x === 0)).toBe(true);
    expect(() => weightVector([...names, 'extra'], {})).toThrow(RangeError);
    expect(() => weightVector([...names, 'extra'], {})).toThrow(exactly('names must hold at most 10000 key shapes, got 10001'));
  });

  it('weights must be a record: null, a number and an array are refused by what they are', () => {
    for (const [weights, shown] of [
      [null, 'null'],
      [5, '5'],
      [[0.5], 'an array of length 1'],
    ] as const) {
      expect(() => weightVector(['a'], weights as unknown as Record<string, number>), shown).toThrow(TypeError);
      expect(() => weightVector(['a'], weights as unknown as Record<string, number>), shown).toThrow(exactly(`weights must be an object of weights by name, got ${shown}`));
    }
  });

  it('a key of 40 characters is named in full; one of 41 is cut to 40 and an ellipsis', () => {
    const k40 = 'k'.repeat(40);
    const k41 = 'q'.repeat(41);
    expect(() => weightVector(['happy'], { [k40]: 1 })).toThrow(exactly(`weights.${k40} is not a key shape; the shapes are happy`));
    expect(() => weightVector(['happy'], { [k41]: 1 })).toThrow(exactly(`weights.${'q'.repeat(40)}… is not a key shape; the shapes are happy`));
    expect(() => weightVector([k41], { [k41]: Number.NaN })).toThrow(exactly(`weights.${'q'.repeat(40)}… must be a finite number, got NaN`));
    expect(weightVector([k41], { [k41]: 0.5 })).toEqual([0.5]);
  });
});

describe('createBlendShapes input checks', () => {
  it('holds at most 10,000 key shapes: 10,000 are accepted, 10,001 refused', () => {
    const many = createBlendShapes([0], Array.from({ length: MAX_SHAPES }, (_, i) => [i]));
    expect(many.count).toBe(10_000);
    expect(Array.from(many.target(9999))).toEqual([9999]);
    expect(Array.from(many.evaluate(Array.from({ length: MAX_SHAPES }, (_, i) => (i === 9999 ? 0.5 : 0))))).toEqual([4999.5]);
    // Entries that are not shapes: a check that let 10,001 through would fail on them instead.
    const tooMany = new Array(MAX_SHAPES + 1).fill('not a shape');
    expect(() => createBlendShapes([0], tooMany)).toThrow(RangeError);
    expect(() => createBlendShapes([0], tooMany)).toThrow(exactly('targets must hold at most 10000 key shapes, got 10001'));
  });

  it('holds at most 2^25 coordinates in all: 10,000 shapes of 3,356 are refused before any is read', () => {
    const n = new Float64Array(3356);
    expect(() => createBlendShapes(n, new Array(10_000).fill('not a shape'))).toThrow(exactly('targets must hold at most 33554432 coordinates in all, got 10000 shapes of 3356'));
  });

  it('exactly 2^25 coordinates (8,192 shapes of 4,096) pass the total and meet the next rule', () => {
    const n = new Float64Array(4096);
    expect(() => createBlendShapes(n, new Array(8192).fill(n), ['one'])).toThrow(exactly('names has 1 entries but there are 8192 targets; give one name per target'));
  });

  it('names must be an array, even a string as long as the targets', () => {
    expect(() => createBlendShapes(neutral, [right, up], 'ab' as unknown as string[])).toThrow(TypeError);
    expect(() => createBlendShapes(neutral, [right, up], 'ab' as unknown as string[])).toThrow(exactly('names must be an array of strings, got "ab"'));
  });

  it('every name must be a non-empty string, named by index', () => {
    expect(() => createBlendShapes(neutral, [right, up], [5, 'b'] as unknown as string[])).toThrow(TypeError);
    expect(() => createBlendShapes(neutral, [right, up], [5, 'b'] as unknown as string[])).toThrow(exactly('names[0] must be a non-empty string'));
    expect(() => createBlendShapes(neutral, [right, up], ['a', ''])).toThrow(exactly('names[1] must be a non-empty string'));
    expect(createBlendShapes(neutral, [right, up], ['a', 'b']).names).toEqual(['a', 'b']);
  });

  it('a coordinate must be a number: a numeric string or null is refused, naming shape and index', () => {
    expect(() => createBlendShapes(['1', 0] as unknown as number[], [])).toThrow(RangeError);
    expect(() => createBlendShapes(['1', 0] as unknown as number[], [])).toThrow(exactly('neutral[0] must be a finite number of magnitude at most 3.27e+150, got "1"'));
    expect(() => createBlendShapes(neutral, [[0, null]] as unknown as number[][])).toThrow(exactly('targets[0][1] must be a finite number of magnitude at most 3.27e+150, got null'));
  });

  it('coordinates of magnitude exactly 2^500 are accepted, and their difference 2^501 blends exactly', () => {
    const wide = createBlendShapes([MAX_COORDINATE], [[-MAX_COORDINATE]]);
    expect(Array.from(wide.evaluate([0.5]))).toEqual([0]);
    expect(Array.from(wide.target(0))).toEqual([-MAX_COORDINATE]);
    expect(() => createBlendShapes([MAX_COORDINATE * (1 + 2 ** -52)], [])).toThrow(/^neutral\[0\] must be a finite number of magnitude at most 3\.27e\+150, got /);
  });
});

describe('target(index)', () => {
  it('gives each key shape for indices 0 … count − 1', () => {
    expect(Array.from(set.target(0))).toEqual(right);
    expect(Array.from(set.target(1))).toEqual(up);
  });

  it('refuses an index below 0, at count or past it, fractional, NaN or not a number, giving the range', () => {
    for (const [index, shown] of [
      [-1, '-1'],
      [2, '2'],
      [3, '3'],
      [0.5, '0.5'],
      [Number.NaN, 'NaN'],
      ['1', '"1"'],
    ] as const) {
      expect(() => set.target(index as number), shown).toThrow(RangeError);
      expect(() => set.target(index as number), shown).toThrow(exactly(`index must be an integer in [0, 1], got ${shown}`));
    }
  });
});

describe('recipes of action units', () => {
  const units = createBlendShapes([0, 0], [[1, 0], [0, 1]], ['x', 'y']);

  it('recipeShape names the recipe in its messages', () => {
    expect(() => recipeShape(units, [Number.NaN, 0])).toThrow(exactly('recipe[0] must be a finite number, got NaN'));
    expect(() => recipeShape(units, [1])).toThrow(exactly('recipe has 1 entries but there are 2 key shapes; give one weight per shape'));
  });

  it('expandWeights needs at least one recipe', () => {
    expect(() => expandWeights([], [])).toThrow(RangeError);
    expect(() => expandWeights([], [])).toThrow(exactly('recipes must hold at least one recipe'));
  });

  it('holds at most 10,000 recipes: 10,000 are summed, 10,001 refused', () => {
    const recipes = new Array(MAX_SHAPES).fill([1]);
    // Σ of 10,000 halves of 1: 5,000, exact in binary.
    expect(Array.from(expandWeights(recipes, new Array(MAX_SHAPES).fill(0.5)))).toEqual([5000]);
    expect(() => expandWeights([...recipes, [1]], new Array(MAX_SHAPES + 1).fill(0.5))).toThrow(RangeError);
    expect(() => expandWeights([...recipes, [1]], new Array(MAX_SHAPES + 1).fill(0.5))).toThrow(exactly('recipes must hold at most 10000 recipes, got 10001'));
  });

  it('holds at most 10,000 action units per recipe: 10,000 are expanded, 10,001 refused', () => {
    const out = expandWeights([new Array(MAX_SHAPES).fill(0.25)], [2]);
    expect(out.length).toBe(10_000);
    expect(out.every((x) => x === 0.5)).toBe(true);
    expect(() => expandWeights([new Array(MAX_SHAPES + 1).fill(0.25)], [2])).toThrow(RangeError);
    expect(() => expandWeights([new Array(MAX_SHAPES + 1).fill(0.25)], [2])).toThrow(exactly('recipes[0] must hold at most 10000 action-unit intensities, got 10001'));
  });

  it('direct unit intensities must be one per action unit', () => {
    expect(() => expandWeights([[1, 0]], [1], [1])).toThrow(RangeError);
    expect(() => expandWeights([[1, 0]], [1], [1])).toThrow(exactly('units has 1 entries but there are 2 key shapes; give one weight per shape'));
    expect(() => expandWeights([[1, 0]], [1], [0, Number.NaN])).toThrow(exactly('units[1] must be a finite number, got NaN'));
  });

  it('out must be a Float64Array: it is written and returned; a plain array is refused', () => {
    const out = new Float64Array(2);
    // u + 2·(1, 0) + 1·(0.5, 0.5) = (0, 0.25) + (2, 0) + (0.5, 0.5).
    expect(expandWeights([[1, 0], [0.5, 0.5]], [2, 1], [0, 0.25], out)).toBe(out);
    expect(Array.from(out)).toEqual([2.5, 0.75]);
    expect(() => expandWeights([[1, 0]], [1], undefined, [0, 0] as unknown as Float64Array)).toThrow(TypeError);
    expect(() => expandWeights([[1, 0]], [1], undefined, [0, 0] as unknown as Float64Array)).toThrow(exactly('out must be a Float64Array, got an array of length 2'));
  });

  it('out must have room for every action unit', () => {
    expect(() => expandWeights([[1, 0]], [1], undefined, new Float64Array(1))).toThrow(RangeError);
    expect(() => expandWeights([[1, 0]], [1], undefined, new Float64Array(1))).toThrow(exactly('out must have room for 2 intensities, got 1'));
  });

  it('a longer out keeps its entries past the action units, with or without direct intensities', () => {
    const plain = new Float64Array([7, 7, 7]);
    expandWeights([[1, 0.5]], [2], undefined, plain);
    expect(Array.from(plain)).toEqual([2, 1, 7]);
    const withUnits = new Float64Array([7, 7, 7]);
    expandWeights([[1, 0.5]], [2], [0.5, 0.5], withUnits);
    expect(Array.from(withUnits)).toEqual([2.5, 1.5, 7]);
  });
});

describe('createWeightTrack input checks', () => {
  const key = { time: 0, weights: [0] };

  it('holds at most 2^25 keys: 2^25 + 1 are refused for their number, 2^25 are read key by key', () => {
    expect(() => createWeightTrack(holes(MAX_BLEND_VALUES + 1) as WeightKey[])).toThrow(RangeError);
    expect(() => createWeightTrack(holes(MAX_BLEND_VALUES + 1) as WeightKey[])).toThrow(exactly('keys must hold at most 33554432 keys, got 33554433'));
    expect(() => createWeightTrack(holes(MAX_BLEND_VALUES) as WeightKey[])).toThrow(exactly('keys[0] must be a key { time, weights }, got undefined'));
  });

  it('every key must be an object: null, a number or a string is refused by index', () => {
    for (const [keys, message] of [
      [[null], 'keys[0] must be a key { time, weights }, got null'],
      [[key, null], 'keys[1] must be a key { time, weights }, got null'],
      [[key, 5], 'keys[1] must be a key { time, weights }, got 5'],
      [[key, { time: 1, weights: [1] }, 'k'], 'keys[2] must be a key { time, weights }, got "k"'],
    ] as const) {
      expect(() => createWeightTrack(keys as unknown as WeightKey[]), message).toThrow(TypeError);
      expect(() => createWeightTrack(keys as unknown as WeightKey[]), message).toThrow(exactly(message));
    }
  });

  it('a key needs at least one weight', () => {
    expect(() => createWeightTrack([{ time: 0, weights: [] }])).toThrow(RangeError);
    expect(() => createWeightTrack([{ time: 0, weights: [] }])).toThrow(exactly('keys[0].weights must hold at least one weight'));
  });

  it('holds at most 2^25 weights in all: 2 keys of 2^24 + 1 are refused before any is read, 2 of 2^24 are read', () => {
    const over = holes(2 ** 24 + 1) as number[];
    expect(() => createWeightTrack([{ time: 0, weights: over }, { time: 1, weights: over }])).toThrow(exactly('keys must hold at most 33554432 weights in all, got 2 keys of 16777217'));
    const at = holes(2 ** 24) as number[];
    expect(() => createWeightTrack([{ time: 0, weights: at }, { time: 1, weights: at }])).toThrow(exactly('keys[0].weights[0] must be a number, got undefined'));
  });
});

describe('sampling a weight track into a buffer', () => {
  const keys = [
    { time: 0, weights: [0, 1] },
    { time: 2, weights: [1, 0] },
  ];

  it('out must have room for the weights, named as weights', () => {
    for (const interpolation of ['linear', 'ease'] as const) {
      expect(() => createWeightTrack(keys, interpolation).sampleInto(1, new Float64Array(1)), interpolation).toThrow(RangeError);
      expect(() => createWeightTrack(keys, interpolation).sampleInto(1, new Float64Array(1)), interpolation).toThrow(exactly('out must have room for 2 weights, got 1'));
    }
  });

  it('a Float32Array is refused (the track writes doubles), naming what it accepts', () => {
    for (const interpolation of ['linear', 'ease'] as const) {
      const out = new Float32Array(2) as unknown as Float64Array;
      expect(() => createWeightTrack(keys, interpolation).sampleInto(1, out), interpolation).toThrow(TypeError);
      expect(() => createWeightTrack(keys, interpolation).sampleInto(1, out), interpolation).toThrow(exactly('out must be a Float64Array or an array, got a Float32Array'));
    }
  });

  it('a plain array longer than the weights keeps its tail', () => {
    const out = [9, 9, 9];
    expect(createWeightTrack(keys, 'linear').sampleInto(0.5, out)).toBe(out);
    // A quarter of the way from (0, 1) to (1, 0).
    expect(out).toEqual([0.25, 0.75, 9]);
  });
});

describe('a linear track at a key time uses that key, not a mix that ends there', () => {
  // The end keys are copied, so they come back bit for bit. An interior key starts its segment
  // [t_k, t_(k+1)): the value there is 1·w_k + 0·w_(k+1). The value is the key's either way; only
  // the sign of a zero shows which key was used (1·(−0) + 0·x is −0 only for x < 0, and a mix
  // ending at the key, 0·w_(k−1) + 1·(−0), is −0 only for w_(k−1) < 0), so −0 is keyed here.
  const track = createWeightTrack(
    [
      { time: 0, weights: [-0, 1] },
      { time: 1, weights: [2, -0] },
      { time: 3, weights: [-1, 2] },
    ],
    'linear',
  );

  it('at the first key', () => {
    const w = track.sample(0);
    expect(Object.is(w[0], -0)).toBe(true);
    expect(w[1]).toBe(1);
  });

  it('at an interior key (between a positive and a negative neighbour)', () => {
    const inner = createWeightTrack(
      [
        { time: 0, weights: [1] },
        { time: 1, weights: [-0] },
        { time: 2, weights: [-1] },
      ],
      'linear',
    );
    expect(Object.is(inner.sample(1)[0], -0)).toBe(true);
    // Between the keys it is the straight line: three quarters of the way from −0 to −1.
    expect(inner.sample(1.75)[0]).toBe(-0.75);
  });

  it('at the last key', () => {
    const end = createWeightTrack(
      [
        { time: 0, weights: [1] },
        { time: 1, weights: [-0] },
      ],
      'linear',
    );
    expect(Object.is(end.sample(1)[0], -0)).toBe(true);
    expect(track.sample(3)).toEqual([-1, 2]);
    expect(track.sample(1)[0]).toBe(2);
  });
});
