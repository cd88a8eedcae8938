/**
 * Generations per second on a 2048 × 2048 torus at 50% random fill: the bit-parallel engine
 * (32 cells per word) against a straightforward one-byte-per-cell implementation
 * (tests/support/life-reference.ts), side by side in one run. Both worlds start from the same
 * cells and are checked equal after a few generations before anything is timed.
 *
 * Same states for every contender: an iteration puts the world back to that checked state (a
 * copy of 0.5 MB of words for the engine, 4 MB of bytes for the peer, timed with the steps) and
 * steps it STEPS generations, so both always evolve generations 4 to 3 + STEPS of the same soup,
 * however many iterations each one runs. (Without the reset the faster contender would be timed
 * on later, sparser generations.) Cell updates per second = iterations per second × STEPS ×
 * 4,194,304.
 *
 * Memory: the engine's state is 1 bit per cell (0.125 bytes; two buffers for double
 * buffering make 0.25), the byte implementation's 1 byte per cell (2 with its second buffer).
 */
import { bench, describe } from 'vitest';
import { Life, parseRLE } from '../../src/math/life/index.ts';
import { ByteLife } from '../support/life-reference.ts';
import { readFileSync } from 'node:fs';

const SIZE = 2048;
/** Enough samples for a stable mean on a busy machine. */
const options = { time: 2000, iterations: 20, warmupIterations: 3 };
/** The byte-per-cell peer takes ~0.3 s an iteration (10 generations): fewer samples. */
const slow = { time: 0, iterations: 8, warmupIterations: 1 };
const CELLS = SIZE * SIZE;

function pair(rule: { birth: number[]; survive: number[] }): { bits: Life; bytes: ByteLife } {
  const bits = new Life(SIZE, SIZE, { topology: 'torus', rule });
  bits.randomize(0.5, 2048);
  const bytes = new ByteLife(SIZE, SIZE, 'torus', rule);
  for (let y = 0; y < SIZE; y++) for (let x = 0; x < SIZE; x++) if (bits.get(x, y)) bytes.set(x, y);
  // Same answers, or the comparison means nothing.
  for (let g = 0; g < 3; g++) {
    bits.step();
    bytes.step();
  }
  for (let y = 0; y < SIZE; y++) {
    for (let x = 0; x < SIZE; x++) if (bits.get(x, y) !== bytes.get(x, y)) throw new Error(`the implementations disagree at (${x}, ${y})`);
  }
  return { bits, bytes };
}

const conway = pair({ birth: [3], survive: [2, 3] });
const highlife = pair({ birth: [3, 6], survive: [2, 3] });
/** Generations per iteration, from the saved state. */
const STEPS = 10;

/** An iteration of each contender: back to the saved state, then STEPS generations. */
function fromSaved(worlds: { bits: Life; bytes: ByteLife }): { bits: () => void; bytes: () => void } {
  const words = worlds.bits.words.slice();
  const generation = worlds.bits.generation;
  const bytes = worlds.bytes.snapshot();
  const runs = {
    bits: () => {
      worlds.bits.adopt(words, generation);
      worlds.bits.step(STEPS);
    },
    bytes: () => {
      worlds.bytes.restore(bytes);
      for (let g = 0; g < STEPS; g++) worlds.bytes.step();
    },
  };
  // Same answers after an iteration, or the comparison means nothing.
  runs.bits();
  runs.bytes();
  for (let y = 0; y < SIZE; y++) {
    for (let x = 0; x < SIZE; x++) if (worlds.bits.get(x, y) !== worlds.bytes.get(x, y)) throw new Error(`the implementations disagree at (${x}, ${y}) after an iteration`);
  }
  return runs;
}
const conwayRuns = fromSaved(conway);
const highlifeRuns = fromSaved(highlife);

console.log(
  `state per cell: bit-parallel ${conway.bits.words.byteLength / CELLS} bytes per buffer (${(2 * conway.bits.words.byteLength) / CELLS} double-buffered); ` +
    `one byte per cell: 1 byte per buffer. One generation = ${CELLS.toLocaleString('en')} cell updates.`,
);

describe(`Conway B3/S23, 2048 × 2048 torus, 50% random fill — reset and ${STEPS} generations per iteration`, () => {
  bench('bit-parallel Life (32 cells per Uint32 word)', conwayRuns.bits, options);
  bench('one byte per cell', conwayRuns.bytes, slow);
});

describe(`HighLife B36/S23 (the general-rule kernel), 2048 × 2048 torus, 50% random fill — reset and ${STEPS} generations per iteration`, () => {
  bench('bit-parallel Life, any B/S rule', highlifeRuns.bits, options);
  bench('one byte per cell', highlifeRuns.bytes, slow);
});

// A sparse world: empty rows and words are skipped, so a gun in a huge world is cheap.
const gun = new Life(SIZE, SIZE, { topology: 'torus' });
gun.place(parseRLE(readFileSync('public/patterns/gosper-glider-gun.rle', 'utf8')), 100, 100);
const gunBytes = new ByteLife(SIZE, SIZE, 'torus');
for (let y = 0; y < SIZE; y++) for (let x = 0; x < SIZE; x++) if (gun.get(x, y)) gunBytes.set(x, y);

const gunRuns = fromSaved({ bits: gun, bytes: gunBytes });

describe(`a Gosper glider gun alone in a 2048 × 2048 torus — reset and ${STEPS} generations per iteration`, () => {
  bench('bit-parallel Life (skips empty rows and words)', gunRuns.bits, options);
  bench('one byte per cell', gunRuns.bytes, slow);
});

// ——— HashLife against the bit-parallel engine: where each wins ———
// Each iteration starts from the pattern and reaches the same generation, in a fresh engine
// (HashLife's memo starts empty every time). The answers are checked equal before timing.

import { HashLife } from '../../src/math/life/index.ts';
import { createRandom } from '../../src/math/shared/random.ts';

const TARGET = 4096;
const few = { time: 0, iterations: 6, warmupIterations: 1 };

/** Steps a grid `generations` forward in as few calls as its per-call limit allows (a big world refuses thousands in one call). */
function stepGrid(grid: Life, generations: number): void {
  for (let left = generations; left > 0; ) {
    const n = Math.min(left, grid.maxGenerationsPerStep);
    grid.step(n);
    left -= n;
  }
}

/** Both engines to `target` generations from the same cells; throws unless they agree. */
function agreeing(cells: [number, number][], size: number, at: [number, number], target: number): void {
  const grid = new Life(size, size, { topology: 'bounded' });
  for (const [x, y] of cells) grid.set(x + at[0], y + at[1]);
  stepGrid(grid, target);
  const plane = new HashLife();
  for (const [x, y] of cells) plane.set(x, y);
  plane.step(target);
  const box = grid.bounds();
  if (!box || box.x === 0 || box.y === 0 || box.x + box.width === size || box.y + box.height === size) throw new Error('the grid is too small for this comparison');
  if (BigInt(grid.population) !== plane.population) throw new Error(`the engines disagree: ${grid.population} against ${plane.population}`);
}

const gunCells = parseRLE(readFileSync('public/patterns/gosper-glider-gun.rle', 'utf8')).cells;
// Paul Callahan's 10-cell seed of a block-laying switch engine (1997), moving off diagonally at c/12.
const engineCells = parseRLE('x = 8, y = 6\n6bob$4bob2o$4bobob$4bo3b$2bo5b$obo!').cells;
const soupCells: [number, number][] = [];
{
  const random = createRandom(256);
  for (let y = 0; y < 256; y++) for (let x = 0; x < 256; x++) if (random.next() < 0.35) soupCells.push([x, y]);
}
agreeing(gunCells, 2048, [8, 8], TARGET);
agreeing(engineCells, 2048, [1024, 1024], TARGET);
agreeing(soupCells, 1024, [384, 384], 256);

describe(`a Gosper glider gun to generation ${TARGET} (gliders fly 1024 cells)`, () => {
  bench('HashLife (unbounded plane)', () => {
    const plane = new HashLife();
    for (const [x, y] of gunCells) plane.set(x, y);
    plane.step(TARGET);
  }, few);
  bench('bit-parallel Life (2048 × 2048 bounded)', () => {
    const grid = new Life(2048, 2048, { topology: 'bounded' });
    for (const [x, y] of gunCells) grid.set(x + 8, y + 8);
    stepGrid(grid, TARGET);
  }, few);
});

describe(`a block-laying switch engine (10-cell seed) to generation ${TARGET}`, () => {
  bench('HashLife (unbounded plane)', () => {
    const plane = new HashLife();
    for (const [x, y] of engineCells) plane.set(x, y);
    plane.step(TARGET);
  }, few);
  bench('bit-parallel Life (2048 × 2048 bounded)', () => {
    const grid = new Life(2048, 2048, { topology: 'bounded' });
    for (const [x, y] of engineCells) grid.set(x + 1024, y + 1024);
    stepGrid(grid, TARGET);
  }, few);
});

describe('a 256 × 256 random soup (35 %) to generation 256', () => {
  bench('HashLife (unbounded plane)', () => {
    const plane = new HashLife();
    for (const [x, y] of soupCells) plane.set(x, y);
    plane.step(256);
  }, few);
  bench('bit-parallel Life (1024 × 1024 bounded)', () => {
    const grid = new Life(1024, 1024, { topology: 'bounded' });
    for (const [x, y] of soupCells) grid.set(x + 384, y + 384);
    stepGrid(grid, 256);
  }, few);
});
