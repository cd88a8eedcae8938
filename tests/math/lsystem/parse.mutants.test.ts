/**
 * The grammar parser's error reporting and edge cases (issue 18): every error's reason, line,
 * column and span are asserted exactly for hand-built inputs, with the expected place counted
 * from the grammar rules in parse.ts (1-based columns, spaces kept so columns stay put).
 */
import { describe, expect, it } from 'vitest';
import { LSystemSyntaxError, parseLSystem } from '../../../src/math/lsystem/index.ts';

function errorOf(source: string): LSystemSyntaxError {
  try {
    parseLSystem(source);
  } catch (e) {
    if (e instanceof LSystemSyntaxError) return e;
    throw e;
  }
  throw new Error(`parsed without error: ${JSON.stringify(source)}`);
}

/** Asserts the whole error: reason, place, span, the prefixed message and the class name. */
function expectError(source: string, line: number, column: number, reason: string, length = 1): void {
  const e = errorOf(source);
  expect({ name: e.name, reason: e.reason, line: e.line, column: e.column, length: e.length, message: e.message }).toEqual({
    name: 'LSystemSyntaxError',
    reason,
    line,
    column,
    length,
    message: `line ${line}, column ${column}: ${reason}`,
  });
}

const PAREN = (c: string, what: string) => `"${c}" cannot appear in ${what}: parameters such as A(1) are not supported, and weights go on the left of "->"`;
const MISSING_ARROW = 'missing "->": a production reads like "F -> F+F", a directive like "axiom: F"';
const MISSING_SYMBOL = 'missing the symbol to rewrite before "->"';
const ONE_SYMBOL = (found: string) => `the left side rewrites one symbol, found "${found}"; put context symbols before "<" or after ">"`;
const BAD_WEIGHT = (inner: string) => `bad weight "${inner}": a weight is a positive number of at most 1e300, such as 0.3`;
const BAD_ANGLE = (got: string) => `the angle must be a number of degrees, such as 25.7; got "${got}"`;

describe('LSystemSyntaxError', () => {
  it('accepts places from 1 to 2^31 and names a place outside that range', () => {
    const edge = new LSystemSyntaxError('why', 2 ** 31, 2 ** 31, 2 ** 31);
    expect([edge.line, edge.column, edge.length, edge.name]).toEqual([2 ** 31, 2 ** 31, 2 ** 31, 'LSystemSyntaxError']);
    expect(() => new LSystemSyntaxError('why', 0, 1)).toThrow(/^line must be a whole number from 1 to 2\^31, got 0/);
    expect(() => new LSystemSyntaxError('why', 1, 0)).toThrow(/^column must be a whole number from 1 to 2\^31, got 0/);
    expect(() => new LSystemSyntaxError('why', 1, 1, 2 ** 31 + 1)).toThrow(/^length must be a whole number from 1 to 2\^31, got 2147483649/);
    expect(() => new LSystemSyntaxError('why', 2 ** 31 + 1, 1)).toThrow(RangeError);
  });
});

describe('blank lines, whitespace and comments', () => {
  it('skips lines holding only spaces, tabs or a comment', () => {
    const system = parseLSystem('   \n\t\naxiom: F   # start\n  # nothing\nF -> FF # double\n \t ');
    expect(system.axiom).toBe('F');
    expect(system.productions.map((p) => [p.predecessor, p.successor, p.line])).toEqual([['F', 'FF', 5]]);
  });

  it('places "missing ->" just after the last non-space character before a comment', () => {
    expectError('axiom: F\nF  # a note', 2, 2, MISSING_ARROW);
    expectError('axiom: F\n  FG\t', 2, 5, MISSING_ARROW);
  });

  it('points at "=" when it is written instead of "->", also at the first column', () => {
    expectError('axiom: F\nF = G', 2, 3, 'write "->" between a symbol and its successor, not "="');
    expectError('axiom: F\n=F', 2, 1, 'write "->" between a symbol and its successor, not "="');
  });
});

describe('directives', () => {
  it('reads a directive with space before its colon', () => {
    expect(parseLSystem('axiom : F').axiom).toBe('F');
  });

  it('refuses an empty axiom, spanning the directive name', () => {
    expectError('axiom:   ', 1, 1, 'the axiom is empty; write the starting word after "axiom:"', 5);
    expectError('  ω:', 1, 3, 'the axiom is empty; write the starting word after "axiom:"', 1);
  });

  it('names the axiom when it holds a parenthesis', () => {
    expectError('axiom: F(1)', 1, 9, PAREN('(', 'the axiom'));
    expectError('axiom: F)', 1, 9, PAREN(')', 'the axiom'));
    expectError('axiom: (', 1, 8, PAREN('(', 'the axiom'));
  });

  it('names the symbol list that holds a parenthesis', () => {
    expectError('axiom: F\ndraw: F(', 2, 8, PAREN('(', 'the draw list'));
  });

  it('refuses brackets in ignore, draw and move, at the bracket', () => {
    const why = (name: string) => `brackets cannot be listed in ${name}: they push and pop the turtle and give the word its branches`;
    expectError('axiom: F\nignore:  +[', 2, 11, why('ignore'));
    expectError('axiom: F\ndraw: F]', 2, 8, why('draw'));
    expectError('axiom: F\nmove: [', 2, 7, why('move'));
  });

  it('keeps draw and move apart: move goes to move, draw stays "F"', () => {
    const system = parseLSystem('axiom: F\nmove: g');
    expect([system.draw, system.move]).toEqual(['F', 'g']);
    expect(parseLSystem('axiom: F').move).toBe('f');
    expect(parseLSystem('axiom: F\ndraw: Ff').move).toBe('');
    expect(parseLSystem('axiom: F\nignore: +-').ignore).toBe('+-');
  });

  it('refuses a symbol listed in both draw and move, on the move line', () => {
    expectError('axiom: F\ndraw: FG\nmove: gG', 3, 1, '"G" is listed in both draw and move');
    expectError('move: F\naxiom: F', 1, 1, '"F" is listed in both draw and move');
  });

  it('reads production labels p1:, p12: but not other names ending or starting like them', () => {
    expectError('p12: F', 1, 7, MISSING_ARROW);
    expectError('p1: F', 1, 6, MISSING_ARROW);
    const unknown = (name: string) => `unknown directive "${name}"; the directives are axiom, angle, ignore, draw and move`;
    expectError('xp1: F', 1, 1, unknown('xp1'), 3);
    expectError('p1x: F', 1, 1, unknown('p1x'), 3);
  });

  it('reads a production whose successor contains a directive name and colon', () => {
    const system = parseLSystem('axiom: F\nF -> draw:');
    expect(system.draw).toBe('F');
    expect(system.productions.map((p) => p.successor)).toEqual(['draw:']);
  });
});

describe('angle', () => {
  it('reads degrees with a unit and spaces around', () => {
    expect(parseLSystem('axiom: F\nangle: 25 ° ').angle).toBe(25);
    expect(parseLSystem('axiom: F\nangle: -30deg').angle).toBe(-30);
  });

  it('refuses text, an empty value and a unit written first, spanning the trimmed value', () => {
    expectError('angle:  abc ', 1, 9, BAD_ANGLE('abc'), 3);
    expectError('angle:   ', 1, 10, BAD_ANGLE(''), 1);
    expectError('angle: °30', 1, 8, BAD_ANGLE('°30'), 3);
  });
});

describe('symbols', () => {
  it('refuses a character outside the Basic Multilingual Plane, spanning its two code units', () => {
    expectError('axiom: F🌿', 1, 9, 'symbols are single characters, and "🌿" is two; use a letter or sign instead', 2);
  });

  it('refuses lone surrogates at both ends of the surrogate range', () => {
    expectError('axiom: \ud800', 1, 8, 'symbols are single characters, and "\ud800" is two; use a letter or sign instead', 2);
    expectError('axiom: \udfff', 1, 8, 'symbols are single characters, and "\udfff" is two; use a letter or sign instead', 2);
  });

  it('accepts a character just above the surrogates among spaces', () => {
    expect(parseLSystem('axiom: \ue000 F').axiom).toBe('\ue000F');
  });

  it('refuses control characters with their code point, up to U+001F', () => {
    expectError('axiom: F\u0007', 1, 9, 'control character U+0007 cannot be a symbol');
    expectError('axiom: F G\u001f', 1, 11, 'control character U+001f cannot be a symbol');
  });
});

describe('arrows', () => {
  it('takes whichever arrow comes first; the other is part of the successor', () => {
    const system = parseLSystem('axiom: F\nF -> G → H\nA → B -> C');
    expect(system.productions.map((p) => [p.predecessor, p.successor])).toEqual([['F', 'G→H'], ['A', 'B->C']]);
  });

  it('reads a production without spaces', () => {
    expect(parseLSystem('axiom: F\nF->G').productions.map((p) => [p.predecessor, p.successor])).toEqual([['F', 'G']]);
  });

  it('finds an arrow at the start of the line and reports the missing symbol there', () => {
    expectError('axiom: F\n->F', 2, 1, MISSING_SYMBOL);
    expectError('axiom: F\n→F', 2, 1, MISSING_SYMBOL);
    expectError('axiom: F\n->F→', 2, 1, MISSING_SYMBOL);
  });
});

describe('left side', () => {
  it('points at the second symbol of a left side that has two', () => {
    expectError('axiom: F\n  F G -> x', 2, 5, ONE_SYMBOL('FG'));
    expectError('axiom: F\nx: F -> G', 2, 2, ONE_SYMBOL('x:F'));
  });

  it('blanks a label so later columns stay put', () => {
    expectError('axiom: F\np1: F G -> x', 2, 7, ONE_SYMBOL('FG'));
    expectError('axiom: F\nXp1: a -> b', 2, 2, ONE_SYMBOL('Xp1:a'));
    const system = parseLSystem('axiom: F\np12: F -> G\np1 : A -> B');
    expect(system.productions.map((p) => [p.predecessor, p.successor])).toEqual([['F', 'G'], ['A', 'B']]);
  });

  it('places "missing the symbol" after "<", at ">" or at the arrow', () => {
    expectError('axiom: F\na < > b -> G', 2, 4, MISSING_SYMBOL);
    expectError('axiom: F\n< -> G', 2, 2, MISSING_SYMBOL);
    expectError('axiom: F\n> a -> G', 2, 1, MISSING_SYMBOL);
    expectError('axiom: F\n  > a -> G', 2, 3, MISSING_SYMBOL);
    expectError('axiom: F\n   -> G', 2, 4, MISSING_SYMBOL);
  });

  it('names the left side when a ")" is left after the weight', () => {
    expectError('axiom: F\n(1) F ) -> G', 2, 7, PAREN(')', 'the left side'));
  });
});

describe('weights', () => {
  it('reads a weight before or after the symbol', () => {
    const system = parseLSystem('axiom: F\n(2) F -> G\nF (0.5) -> H\nF (1e300) -> I');
    expect(system.productions.map((p) => p.weight)).toEqual([2, 0.5, 1e300]);
  });

  it('refuses zero, negative, past 1e300 and non-numbers, spanning the parentheses', () => {
    expectError('axiom: F\nF (0) -> G', 2, 3, BAD_WEIGHT('0'), 3);
    expectError('axiom: F\nF (-1) -> G', 2, 3, BAD_WEIGHT('-1'), 4);
    expectError('axiom: F\nF (2e300) -> G', 2, 3, BAD_WEIGHT('2e300'), 7);
    expectError('axiom: F\nF ( x ) -> G', 2, 3, BAD_WEIGHT('x'), 5);
    expectError('axiom: F\nF () -> G', 2, 3, BAD_WEIGHT(''), 2);
  });

  it('blanks the weight so the columns after it stay put', () => {
    expectError('axiom: F\n(2) F G -> x', 2, 7, ONE_SYMBOL('FG'));
  });

  it('refuses a ")" that closes no "(", at the ")"', () => {
    expectError('axiom: F\nF) -> G', 2, 2, 'this ")" closes no "("');
    expectError('axiom: F\n)F -> G', 2, 1, 'this ")" closes no "("');
    expectError('axiom: F\nF ) (2) -> G', 2, 3, 'this ")" closes no "("');
  });

  it('refuses a "(" with no ")" and a second weight', () => {
    expectError('axiom: F\nF (2 -> G', 2, 3, 'a weight opened with "(" needs a closing ")"');
    expectError('axiom: F\nF (2) (3) -> G', 2, 7, 'a production has at most one weight');
  });
});

describe('contexts', () => {
  it('refuses a second "<" or ">", at the second one', () => {
    const lt = 'only one "<" may separate the left context from the symbol';
    const gt = 'only one ">" may separate the symbol from the right context';
    expectError('axiom: F\na < b < F -> G', 2, 7, lt);
    expectError('axiom: F\n< a < F -> G', 2, 5, lt);
    expectError('axiom: F\nF > a > b -> G', 2, 7, gt);
    expectError('axiom: F\n> F > a -> G', 2, 5, gt);
  });

  it('refuses ">" before "<", at the ">"', () => {
    const why = 'write the left context before "<" and the right context after ">"';
    expectError('axiom: F\nF > a < b -> G', 2, 3, why);
    expectError('axiom: F\n> F < a -> G', 2, 1, why);
  });

  it('refuses an empty context and names its side and sign', () => {
    expectError('axiom: F\n< F -> G', 2, 1, 'the left context after "<" is empty; write "*" for any');
    expectError('axiom: F\nF > -> G', 2, 4, 'the right context after ">" is empty; write "*" for any');
  });

  it('refuses brackets in a context, at the bracket', () => {
    expectError('axiom: F\n[a < F -> G', 2, 1, 'the left context cannot contain brackets: matching skips branches by itself');
    expectError('axiom: F\nF > a] -> G', 2, 6, 'the right context cannot contain brackets: matching skips branches by itself');
  });

  it('names the context that holds a stray ")"', () => {
    expectError('axiom: F\n(1) a ) < F -> G', 2, 7, PAREN(')', 'the left context'));
  });

  it('reads both contexts and "*" as any', () => {
    const [p, q] = parseLSystem('axiom: F\nab < F > cd -> G\n* < F > * -> H').productions;
    expect([p!.left, p!.predecessor, p!.right, q!.left, q!.right]).toEqual(['ab', 'F', 'cd', '', '']);
  });
});

describe('successor', () => {
  it('names the successor when it holds a parenthesis', () => {
    expectError('axiom: F\nF -> G(1)', 2, 7, PAREN('(', 'a successor'));
  });
});
