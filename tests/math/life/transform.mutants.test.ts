/**
 * orient on boxes that are not square, where a swapped width and height shows, against an
 * independent reference: the pattern drawn as rows of characters, mirrored by reversing each row
 * and turned clockwise by reading the columns bottom to top. And the checks of the orientation.
 */
import { describe, expect, it } from 'vitest';
import { orient, parseCells, parsePackedPattern, type Pattern } from '../../../src/math/life/index.ts';

/** The pattern as rows of 'O' and '.' (y down). */
function rows(p: { width: number; height: number; cells: [number, number][] }): string[] {
  const grid = Array.from({ length: p.height }, () => new Array<string>(p.width).fill('.'));
  for (const [x, y] of p.cells) grid[y]![x] = 'O';
  return grid.map((r) => r.join(''));
}

/** Mirror left–right: every row read backwards. */
const mirrored = (g: string[]): string[] => g.map((r) => [...r].reverse().join(''));

/** A quarter turn clockwise (y down): the new row i is the old column i read from the bottom up. */
function quarterTurn(g: string[]): string[] {
  const h = g.length;
  const w = g[0]?.length ?? 0;
  return Array.from({ length: w }, (_, i) => Array.from({ length: h }, (_, j) => g[h - 1 - j]![i]).join(''));
}

/** The cells of character rows, row by row, then column by column. */
function cellsOf(g: string[]): [number, number][] {
  const cells: [number, number][] = [];
  g.forEach((r, y) => [...r].forEach((ch, x) => ch === 'O' && cells.push([x, y])));
  return cells;
}

/** A pattern of w × h cells from a fixed pseudo-random fill (about 45 % alive), with both corners of its first row alive. */
function boxPattern(w: number, h: number, seed: number): Pattern {
  let state = seed * 2654435761 + w * 40503 + h;
  const text = Array.from({ length: h }, (_, y) =>
    Array.from({ length: w }, (_, x) => {
      state = (state * 1103515245 + 12345) % 2 ** 31;
      return (y === 0 && (x === 0 || x === w - 1)) || state / 2 ** 31 < 0.45 ? 'O' : '.';
    }).join(''),
  ).join('\n');
  return parseCells(text);
}

describe('orient: non-square boxes against rows turned and mirrored by hand', () => {
  it('a 3 × 2 box keeps its width and height for 0 and 2 turns and swaps them for 1 and 3', () => {
    const bar = parseCells('OOO\nO..');
    const size = (turns: number, flip: boolean) => {
      const p = orient(bar, { turns, flip });
      return [p.width, p.height];
    };
    for (const flip of [false, true]) {
      expect(size(0, flip)).toEqual([3, 2]);
      expect(size(1, flip)).toEqual([2, 3]);
      expect(size(2, flip)).toEqual([3, 2]);
      expect(size(3, flip)).toEqual([2, 3]);
    }
    // Half a turn of   OOO   is   ..O
    //                  O..        OOO
    expect(rows(orient(bar, { turns: 2, flip: false }))).toEqual(['..O', 'OOO']);
  });

  it('every box from 1 × 1 to 5 × 4, every turn count from −5 to 8, with and without the mirror', () => {
    for (let w = 1; w <= 5; w++) {
      for (let h = 1; h <= 4; h++) {
        for (const seed of [1, 2]) {
          const pattern = boxPattern(w, h, seed);
          for (const flip of [false, true]) {
            for (let turns = -5; turns <= 8; turns++) {
              let g = rows(pattern);
              if (flip) g = mirrored(g);
              for (let k = 0; k < ((turns % 4) + 4) % 4; k++) g = quarterTurn(g);
              const got = orient(pattern, { turns, flip });
              const where = `${w} × ${h}, seed ${seed}, turns ${turns}, flip ${flip}`;
              expect([got.width, got.height], where).toEqual([g[0]!.length, g.length]);
              expect(got.cells, where).toEqual(cellsOf(g));
              expect(rows(got), where).toEqual(g);
            }
          }
        }
      }
    }
  });

  it('packed cells of a 4 × 1 bar stand up as a 1 × 4 column for odd turns and lie as 4 × 1 for even ones', () => {
    const bar = parsePackedPattern('OO.O');
    for (const turns of [0, 2, 4, -2]) {
      const p = orient(bar, { turns, flip: false });
      expect([p.width, p.height]).toEqual([4, 1]);
    }
    expect([...orient(bar, { turns: 2, flip: false }).cells]).toEqual([0, 0, 2, 0, 3, 0]); // O.OO
    const up = orient(bar, { turns: 1, flip: false });
    expect([up.width, up.height]).toEqual([1, 4]);
    expect([...up.cells]).toEqual([0, 0, 0, 1, 0, 3]);
    const down = orient(bar, { turns: 3, flip: true });
    expect([down.width, down.height]).toEqual([1, 4]);
    expect([...down.cells]).toEqual([0, 0, 0, 1, 0, 3]); // mirrored O.OO, then turned back: top to bottom O O . O
  });
});

describe('orient: the orientation is checked, with a message naming what was wrong', () => {
  const glider = parseCells('.O.\n..O\nOOO');

  it('refuses an orientation that is not an object', () => {
    expect(() => orient(glider, null as never)).toThrow(/^orientation must be \{ turns, flip \}, got null/);
    expect(() => orient(glider, 1 as never)).toThrow(/^orientation must be \{ turns, flip \}, got 1/);
    expect(() => orient(glider, 'upright' as never)).toThrow(TypeError);
    expect(() => orient(glider, 'upright' as never)).toThrow(/^orientation must be \{ turns, flip \}, got "upright"/);
  });

  it('refuses turns that are not whole, and accepts any whole number of turns', () => {
    expect(() => orient(glider, { turns: 1.5, flip: false })).toThrow(/^orientation\.turns must be an integer, got 1\.5/);
    expect(() => orient(glider, { turns: Number.NaN, flip: false })).toThrow(/^orientation\.turns must be a finite number/);
    expect(() => orient(glider, { turns: '1' as never, flip: false })).toThrow(/^orientation\.turns must be a number, got "1"/);
    // Just inside: −1 turn is 3, 5 turns are 1.
    expect(orient(glider, { turns: -1, flip: false }).cells).toEqual(orient(glider, { turns: 3, flip: false }).cells);
    expect(orient(glider, { turns: 5, flip: false }).cells).toEqual(orient(glider, { turns: 1, flip: false }).cells);
  });

  it('refuses a flip that is not true or false (a truthy 1 or "yes" is not taken for true)', () => {
    expect(() => orient(glider, { turns: 0, flip: 1 as never })).toThrow(/^orientation\.flip must be true or false, got 1/);
    expect(() => orient(glider, { turns: 0, flip: 'yes' as never })).toThrow(/^orientation\.flip must be true or false, got "yes"/);
    expect(() => orient(glider, { turns: 0 } as never)).toThrow(/^orientation\.flip must be true or false, got undefined/);
    expect(rows(orient(glider, { turns: 0, flip: true }))).toEqual(['.O.', 'O..', 'OOO']);
  });
});
