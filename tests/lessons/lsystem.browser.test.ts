import { afterEach, describe, expect, it } from 'vitest';
import { userEvent } from 'vitest/browser';
import '../../lessons/lsystem/lsystem.ts';
import type { AnimaLsystem } from '../../lessons/lsystem/lsystem.ts';
import { LineSegments } from 'three';
import { LineSegments2 } from 'three/addons/lines/LineSegments2.js';
import { Figure3D } from '../../src/render/figure-3d.ts';
import type { DrawJob, JobMessage, JobReply } from '../../lessons/lsystem/lsystem-job.ts';
import type { Port } from '../../src/ui/worker-port.ts';
import { $, $$, cleanup, figureCanvas, inkedPixels, mount, press, settle } from '../support/harness.ts';

afterEach(cleanup);

async function lesson(attributes: Record<string, string> = {}) {
  const { element } = await mount<AnimaLsystem>('anima-lsystem', attributes);
  return element;
}

function stepperButton(el: AnimaLsystem, label: string): HTMLButtonElement {
  return $(el, 'anima-stepper').shadowRoot!.querySelector<HTMLButtonElement>(`button[aria-label="${label}"]`)!;
}

function derivationLines(el: AnimaLsystem): string[] {
  return $$(el, '.derivation li .word').map((w) => w.textContent ?? '');
}

function visibleLabels(el: AnimaLsystem): string[] {
  return $$(el, '.anima-figure-labels .anima-label').filter((l) => l.style.display !== 'none').map((l) => l.textContent ?? '');
}

/** Types at the end of the grammar editor, as a student would, and waits for the pause that applies it. */
async function typeIntoGrammar(el: AnimaLsystem, keys: string) {
  const editor = $<HTMLTextAreaElement>(el, '#grammar');
  editor.focus();
  editor.setSelectionRange(editor.value.length, editor.value.length);
  await userEvent.keyboard(keys);
  await new Promise((r) => setTimeout(r, 350));
  await settle(el);
}

async function untilDerived(el: AnimaLsystem) {
  for (let i = 0; i < 200 && el.busy; i++) await new Promise((r) => requestAnimationFrame(r));
  await settle(el);
}

describe('the L-system lesson opens on the reference’s plant (Fig 16.27)', () => {
  it('lists the reference’s derivation S ⇒ A ⇒ [+B]fA ⇒ … ⇒ [+ff@]f[+ff@]ff@ exactly', async () => {
    const el = await lesson();
    expect(derivationLines(el)).toEqual(['S', 'A', '[+B]fA', '[+fB]f[+B]fA', '[+ff@]f[+fB]fB', '[+ff@]f[+ff@]ff@']);
    expect($(el, '.counts').textContent).toContain('16 symbols · 7 segments · 3 leaves');
  });

  it('marks the nonterminals in the words', async () => {
    const el = await lesson();
    const marked = $$(el, '.derivation li')[3]!.querySelectorAll('mark.nt');
    expect([...marked].map((m) => m.textContent)).toEqual(['B', 'B', 'A']);
  });

  it('draws the plant into its canvas', async () => {
    const el = await lesson();
    const pixels = inkedPixels(figureCanvas(el));
    expect(pixels.inked).toBeGreaterThan(pixels.total * 0.003);
    expect(pixels.inked).toBeLessThan(pixels.total * 0.5);
    expect(el.geometry!.segmentCount).toBe(7);
    expect(el.geometry!.leafCount).toBe(3);
  });
});

describe('stepping through the derivation', () => {
  it('Step back shows the previous word, with its nonterminals labelled in the figure', async () => {
    const el = await lesson();
    const canvas = figureCanvas(el);
    const before = canvas.toDataURL();
    stepperButton(el, 'Step back').click();
    await settle(el);
    expect(el.shown).toBe(4);
    expect(el.word!.toString()).toBe('[+ff@]f[+fB]fB');
    expect($$(el, '.derivation li.current .word')[0]!.textContent).toBe('[+ff@]f[+fB]fB');
    expect(visibleLabels(el).sort()).toEqual(['B', 'B']);
    expect(canvas.toDataURL()).not.toBe(before);
    expect($(el, 'anima-stepper').shadowRoot!.querySelector('.status')!.textContent).toBe('Step 4 of 5: [+ff@]f[+fB]fB');
  });

  it('arrow keys step, each step draws something different, and Home goes back to the axiom', async () => {
    const el = await lesson({ shown: '1' });
    const canvas = figureCanvas(el);
    const seen = new Set<string>([canvas.toDataURL()]);
    for (let k = 2; k <= 5; k++) {
      await press(stepperButton(el, 'Step back'), '{ArrowRight}');
      await settle(el);
      expect(el.shownStep).toBe(k);
      seen.add(canvas.toDataURL());
    }
    expect(seen.size).toBe(5);
    await press(stepperButton(el, 'Step back'), '{Home}');
    await settle(el);
    expect(el.word!.toString()).toBe('S');
  });

  it('Play grows the plant step by step, each new step drawn in the order the turtle draws it', async () => {
    const el = await lesson({ shown: '0' });
    stepperButton(el, 'Play').click();
    let smallest = 1;
    const started = performance.now();
    while (performance.now() - started < 2500 && el.shownStep < 2) {
      await new Promise((r) => requestAnimationFrame(r));
      if (el.shownStep >= 1) smallest = Math.min(smallest, el.scene.revealedFraction);
    }
    expect(el.shownStep).toBeGreaterThanOrEqual(2);
    expect(smallest).toBeLessThan(1);
    stepperButton(el, 'Pause').click();
    await settle(el);
    expect(el.scene.revealedFraction).toBe(1);
  });

  it('the steps slider derives further and shows the live symbol count', async () => {
    const el = await lesson();
    el.loadPreset('koch-snowflake');
    await settle(el);
    // F--F--F with F → F+F--F+F: 3·4ⁿ F, and 7 + 7·3·(4ⁿ − 1)/3 symbols; n = 4 gives 1,792.
    expect($$(el, '.readout').map((r) => r.textContent).join(' ')).toContain('Step 4 has 1,792 symbols');
    const range = $(el, 'anima-slider').shadowRoot!.querySelector<HTMLInputElement>('input[type=range]')!;
    await press(range, '{ArrowRight}');
    await settle(el);
    expect(el.steps).toBe(5);
    expect(el.geometry!.segmentCount).toBe(3 * 4 ** 5);
  });
});

describe('editing the grammar', () => {
  it('typing a production changes the derivation and the drawing', async () => {
    const el = await lesson();
    const canvas = figureCanvas(el);
    const before = canvas.toDataURL();
    await typeIntoGrammar(el, '{Enter}f -> ff');
    expect(el.grammar.endsWith('f -> ff')).toBe(true);
    expect(el.parseError).toBeNull();
    expect(el.word!.length).toBeGreaterThan(16);
    expect(canvas.toDataURL()).not.toBe(before);
  });

  it('a syntax error is marked at its line and column, with the message beside it, and the last drawing stays', async () => {
    const el = await lesson();
    const canvas = figureCanvas(el);
    const before = canvas.toDataURL();
    await typeIntoGrammar(el, '{Enter}C = ff');
    const error = $(el, '#grammar-error');
    expect(error.textContent).toContain('Line 10, column 3:');
    expect(error.textContent).toContain('write "->"');
    expect($(el, '.gutter span.bad').textContent).toBe('10');
    expect($(el, '.backdrop mark.bad').textContent).toBe('=');
    expect($(el, '#grammar').getAttribute('aria-invalid')).toBe('true');
    // The drawing and the derivation are the last good ones; the student's text is kept.
    expect(canvas.toDataURL()).toBe(before);
    expect(derivationLines(el).at(-1)).toBe('[+ff@]f[+ff@]ff@');
    expect(el.grammar.endsWith('C = ff')).toBe(true);
    // "Go to the error" selects the offending character in the editor.
    $<HTMLButtonElement>(el, '#grammar-error button').click();
    const editor = $<HTMLTextAreaElement>(el, '#grammar');
    expect(editor.value.slice(editor.selectionStart, editor.selectionEnd)).toBe('=');
    // Fixing it clears the message.
    await typeIntoGrammar(el, '{Backspace}{Backspace}{Backspace}{Backspace}-> ff');
    expect(el.parseError).toBeNull();
    expect($(el, '#grammar-error').textContent!.trim()).toBe('');
  });

  it('a "]" without "[" in a successor is refused in place', async () => {
    const el = await lesson();
    await typeIntoGrammar(el, '{Enter}B -> f]');
    expect($(el, '#grammar-error').textContent).toContain('Line 10, column 7: this "]" closes no "["');
    expect(el.geometry!.segmentCount).toBe(7);
  });

  it('a grammar given as an attribute with an error says so and draws nothing', async () => {
    const el = await lesson({ grammar: 'F -> FF' });
    expect($(el, '#grammar-error').textContent).toContain('Line 1, column 1: no axiom');
    expect($(el, '.figure-empty').textContent).toContain('Fix the grammar');
  });

  it('the angle slider rewrites the angle line of the grammar', async () => {
    const el = await lesson();
    const angle = $$(el, 'anima-slider')[1]!.shadowRoot!.querySelector<HTMLInputElement>('input[type=number]')!;
    angle.value = '45';
    angle.dispatchEvent(new Event('change'));
    await settle(el);
    expect(el.grammar).toContain('angle: 45');
    expect(el.system!.angle).toBe(45);
  });
});

describe('growth that runs away', () => {
  it('stops before a step passes a million symbols, keeps the last step that fits, and says why', { timeout: 120_000 }, async () => {
    const el = await lesson({ grammar: 'axiom: F\nF -> FFFFFFFFFF', steps: '9', shown: '9' });
    await untilDerived(el);
    expect(el.words.length - 1).toBe(6);
    expect(el.word!.length).toBe(1_000_000);
    expect($(el, '.derivation-box .warning').textContent).toContain('Step 7 would have 10,000,000 symbols');
    expect(el.geometry!.segmentCount).toBe(1_000_000);
    const pixels = inkedPixels(figureCanvas(el));
    expect(pixels.inked).toBeGreaterThan(0);
  });

  it('nesting deeper than the turtle allows gives a message and keeps the last drawing', async () => {
    const el = await lesson();
    el.loadPreset('fig-1-24a');
    await settle(el);
    expect(el.geometry!.segmentCount).toBe(3125);
    el.grammar = `axiom: ${'['.repeat(5001)}F${']'.repeat(5001)}`;
    await settle(el);
    expect(el.parseError).toBeNull();
    expect($(el, '.derivation-box .warning').textContent).toContain('brackets nest deeper than maxDepth = 5000');
    expect(el.geometry!.segmentCount).toBe(3125);
  });
});

describe('choices: recorded, or random with a seed', () => {
  it('random choices with a seed give a plant that the next seed changes', async () => {
    const el = await lesson();
    $<HTMLInputElement>(el, '.choices input[type=radio]:not(:checked)').click();
    await settle(el);
    expect(el.choose).toBe('random');
    const first = el.words.map(String).join(' ');
    const button = $$<HTMLButtonElement>(el, '.choices button').find((b) => b.textContent === 'Next seed')!;
    let different = false;
    for (let i = 0; i < 5 && !different; i++) {
      button.click();
      await settle(el);
      different = el.words.map(String).join(' ') !== first;
    }
    expect(different).toBe(true);
    expect(el.seed).toBeGreaterThan(1);
  });

  it('a bad list of recorded choices is refused with a message, and the derivation keeps the old list', async () => {
    const el = await lesson();
    const input = $<HTMLInputElement>(el, '#choices-text');
    input.value = '- | 0 | x';
    $<HTMLFormElement>(el, '.choices-form').requestSubmit();
    await settle(el);
    expect($(el, '#choices-error').textContent).toContain('step 3 of the choices has "x"');
    expect(el.choices).toBe('- | 0 | 0 0 | 1 0 1 | 1 1');
    expect(derivationLines(el).at(-1)).toBe('[+ff@]f[+ff@]ff@');
  });

  it('recorded choices that run out stop the derivation with an explanation', async () => {
    const el = await lesson({ choices: '- | 0 | 0 0' });
    expect(el.words.length - 1).toBe(3);
    expect($(el, '.derivation-box .warning').textContent).toContain('recorded choices do not fit');
  });
});

describe('presets and views', () => {
  it('the Fig 1.24a plant has 5ⁿ segments', async () => {
    const el = await lesson();
    el.loadPreset('fig-1-24a');
    await settle(el);
    expect(el.geometry!.segmentCount).toBe(5 ** 5);
    expect(inkedPixels(figureCanvas(el)).inked).toBeGreaterThan(1000);
  });

  it('switching to 3D draws the 3D Hilbert curve in a Figure3D', async () => {
    const el = await lesson();
    el.loadPreset('hilbert-3d');
    await settle(el);
    expect(el.view).toBe('3d');
    expect(el.scene.figure).toBeInstanceOf(Figure3D);
    expect(inkedPixels(figureCanvas(el)).inked).toBeGreaterThan(1000);
    $<HTMLInputElement>(el, 'input[name=view][value="2d"]').click();
    await settle(el);
    expect(el.scene.figure).not.toBeInstanceOf(Figure3D);
    expect(inkedPixels(figureCanvas(el)).inked).toBeGreaterThan(1000);
  });

  it('draws up to 4,000 segments in fat lines, multisampled, and more in hairlines without multisampling (software WebGL pays per instance and per sample)', async () => {
    const multisampled = (el: AnimaLsystem) => (figureCanvas(el).getContext('webgl2') as WebGL2RenderingContext).getContextAttributes()!.antialias;
    const drawn = (el: AnimaLsystem) => el.scene.figure!.scene.children.filter((o) => typeof o.userData.offset === 'number');
    const el = await lesson({ grammar: 'axiom: F\nF -> FF', steps: '11', shown: '11' });
    await untilDerived(el);
    expect(el.geometry!.segmentCount).toBe(2048);
    expect(drawn(el).map((o) => o instanceof LineSegments2)).toEqual([true]);
    expect(multisampled(el)).toBe(true);
    el.steps = 12;
    el.shown = 12;
    await untilDerived(el);
    expect(el.geometry!.segmentCount).toBe(4096);
    expect(drawn(el).every((o) => o instanceof LineSegments && !(o instanceof LineSegments2))).toBe(true);
    expect(multisampled(el)).toBe(false);
    expect(inkedPixels(figureCanvas(el)).inked).toBeGreaterThan(100);
    el.shown = 11;
    await untilDerived(el);
    expect(drawn(el).map((o) => o instanceof LineSegments2)).toEqual([true]);
    expect(multisampled(el)).toBe(true);
    expect(inkedPixels(figureCanvas(el)).inked).toBeGreaterThan(100);
  });

  it('keeps the state in attributes for embedding', async () => {
    const el = await lesson();
    el.loadPreset('stochastic');
    await settle(el);
    expect(el.embedSnippet()).toContain('choose="random"');
    expect(el.embedSnippet()).toContain('grammar="# A stochastic plant');
  });
});

describe('off the main thread (issue 21)', () => {
  it('derives and draws in a worker, and the drawing of a big word arrives in chunks', { timeout: 120_000 }, async () => {
    const el = await lesson({ grammar: 'axiom: F\nF -> FF', steps: '18', shown: '18' });
    await untilDerived(el);
    expect(el.geometry!.segmentCount).toBe(2 ** 18);
    // 262,144 segments in four chunks of 65,536, each drawn as its own object over the chunk's arrays.
    const objects = el.scene.figure!.scene.children.filter((o) => typeof o.userData.offset === 'number');
    expect(objects.map((o) => o.userData.offset as number).sort((a, b) => a - b)).toEqual([0, 65_536, 131_072, 196_608]);
    expect(inkedPixels(figureCanvas(el)).inked).toBeGreaterThan(100);
  });

  it('shows its progress while it works, with a Cancel button; a cancel leaves the lesson idle and says what it kept', { timeout: 120_000 }, async () => {
    const el = await lesson();
    Object.assign(el, { grammar: 'axiom: F\nangle: 25.7\nF -> F[+F]F[-F]F', steps: 40, shown: 40 });
    await el.updateComplete;
    expect(el.busy).toBe(true);
    expect($(el, '.figure-busy').textContent).toMatch(/Deriving step \d+ of 40/);
    expect($(el, '.figure-busy progress')).toBeTruthy();
    $<HTMLButtonElement>(el, '.figure-busy .cancel').click();
    await settle(el);
    expect(el.busy).toBe(false);
    // Where the worker was when the cancel reached it depends on the machine's load: either
    // phase must end idle with its own message (each is checked exactly with a scripted worker below).
    const stopped = $(el, '.stopped').textContent!;
    if (stopped.startsWith('Stopped at step')) {
      expect(el.steps).toBeLessThan(40);
      expect(el.steps).toBe(el.words.length - 1);
      expect(stopped).toMatch(new RegExp(`Stopped at step ${el.steps}`));
      expect(el.geometry!.step).toBe(el.steps);
    } else {
      expect(stopped).toMatch(/^Drawing stopped: \d+ of its \d+ parts are shown\.$/);
    }
  });
});

/**
 * Puts a scripted worker in place of the lesson's: the test sees what the lesson asks for and
 * answers with the messages it chooses, in the order it chooses (a real worker's timing cannot
 * be steered).
 */
function scriptedWorker(el: AnimaLsystem) {
  const inner = el as unknown as { port: Port | null; receive(message: JobReply): void };
  const real = inner.port!;
  real.close();
  const asked: JobMessage[] = [];
  const port: Port = { post: (m) => asked.push(m as JobMessage), onmessage: null, onerror: null, close() {}, threaded: true };
  inner.port = port;
  // The worker failing, as the real port reports it (its handler is for the port it was set on).
  const fail = (message: string) => {
    inner.port = real;
    real.onerror!(message);
  };
  return { asked, reply: (message: JobReply) => inner.receive(message), fail };
}

function chunkOf(index: number, count: number) {
  const positions = new Float32Array(6 * count);
  for (let i = 0; i < count; i++) positions.set([i, 0, 0, i + 1, 0, 0], 6 * i);
  return { type: 'chunk' as const, index, offset: index * count, count, positions, colours: new Float32Array(6 * count).fill(0.5) };
}

/** Words 0 … last of a made-up derivation, `grow` times longer each step. */
const wordsTo = (last: number, grow = 4) => Array.from({ length: last + 1 }, (_, i) => ({ length: grow ** i, head: 'F' }));

/**
 * Answers `job` as the worker does once its words are derived: the words, then the drawing of
 * step `job.shown` as `segments` segments in `chunks` equal parts, of which the first `sent`
 * arrive; then, unless `done` is false, the end of the job.
 */
function drawAnswer(worker: ReturnType<typeof scriptedWorker>, job: DrawJob, { segments, chunks = 1, sent = chunks, done = true }: { segments: number; chunks?: number; sent?: number; done?: boolean }) {
  worker.reply({ type: 'words', id: job.id, from: 0, words: wordsTo(job.steps), error: null, target: job.steps, done: true });
  const summary = { step: job.shown, segmentCount: segments, leafCount: 0, markCount: 0, bounds: [0, -1, 0, segments, 1, 0], depth: 0, marks: [], markText: [] };
  worker.reply({ type: 'drawing', id: job.id, summary, leafMatrices: new Float32Array(0), chunks });
  for (let k = 0; k < sent; k++) worker.reply({ id: job.id, ...chunkOf(k, segments / chunks) });
  if (done) worker.reply({ type: 'done', id: job.id, cancelled: false });
}

/**
 * A lesson on the page with a scripted worker in place of its own, asked for the derivation to
 * `steps` (shown): the worker and the job the lesson posted.
 */
async function askedFor(steps: number, { settled = false } = {}) {
  const el = await lesson();
  if (settled) await settle(el);
  const worker = scriptedWorker(el);
  el.steps = steps;
  el.shown = steps;
  await el.updateComplete;
  return { el, worker, job: worker.asked.at(-1) as DrawJob };
}

describe('cancelling at any moment (issue 21)', () => {
  it('a cancel during the derivation keeps the steps derived, says where it stopped, and draws the last of them', async () => {
    const { el, worker, job } = await askedFor(40);
    worker.reply({ type: 'words', id: job.id, from: 0, words: wordsTo(2, 5), error: null, target: 40, done: false });
    await el.updateComplete;
    expect($(el, '.figure-busy').textContent).toMatch(/Deriving step 3 of 40/);
    const cancelButton = $<HTMLButtonElement>(el, '.figure-busy .cancel');
    cancelButton.focus();
    cancelButton.click();
    expect(worker.asked.at(-1)).toEqual({ type: 'cancel', id: job.id });
    worker.reply({ type: 'done', id: job.id, cancelled: true });
    await el.updateComplete;
    expect(el.steps).toBe(2);
    expect(el.shown).toBe(2);
    expect($(el, '.stopped').textContent).toBe('Stopped at step 2: the derivation to step 40 was cancelled, so the lesson shows step 2, the last one derived.');
    // The Cancel button has gone with the progress; focus is on the notice, not lost to the page.
    await el.updateComplete;
    expect(el.shadowRoot!.activeElement).toBe($(el, '.stopped'));
    // The lesson then asks for the drawing of step 2, and is idle once it is shown.
    const again = worker.asked.at(-1) as DrawJob;
    expect([again.type, again.steps, again.shown]).toEqual(['draw', 2, 2]);
    drawAnswer(worker, again, { segments: 25 });
    await settle(el);
    expect(el.busy).toBe(false);
    expect(el.geometry!.step).toBe(2);
    // The notice stays with the drawing it explains, and goes with the next one.
    expect($$(el, '.stopped')).toHaveLength(1);
    el.shown = 1;
    await el.updateComplete;
    drawAnswer(worker, worker.asked.at(-1) as DrawJob, { segments: 5 });
    await settle(el);
    expect($$(el, '.stopped')).toHaveLength(0);
  });

  it('a job replaced mid-drawing by one that draws nothing (its word cannot be drawn) leaves the lesson idle, with the message', async () => {
    const { el, worker, job: first } = await askedFor(3);
    drawAnswer(worker, first, { segments: 400, chunks: 4, sent: 1, done: false });
    // The reader moves on before the other three parts arrive; the new job's word cannot be drawn.
    el.shown = 2;
    await el.updateComplete;
    const second = worker.asked.at(-1) as DrawJob;
    expect(second.id).toBeGreaterThan(first.id);
    worker.reply({ type: 'words', id: second.id, from: 0, words: wordsTo(3), error: null, target: 3, done: true });
    worker.reply({ type: 'draw-error', id: second.id, message: 'brackets nest deeper than 5000' });
    worker.reply({ type: 'done', id: second.id, cancelled: false });
    await settle(el);
    expect(el.busy).toBe(false);
    expect($$(el, '.warning').map((w) => w.textContent).join(' ')).toContain('brackets nest deeper than 5000. The figure keeps its last drawing.');
  });

  it('a worker that fails mid-job: the lesson says so and is idle, and the next change starts a new worker that draws', async () => {
    const { el, worker } = await askedFor(3, { settled: true });
    expect(el.busy).toBe(true);
    worker.fail('The lesson’s worker stopped with an error (out of memory)');
    await settle(el);
    expect(el.busy).toBe(false);
    expect($$(el, '.warning').map((w) => w.textContent).join(' ')).toContain('The lesson’s worker stopped with an error (out of memory). The figure keeps its last drawing; the next change starts the work again.');
    el.steps = 4;
    el.shown = 4;
    await untilDerived(el);
    expect(el.geometry!.step).toBe(4);
    expect($$(el, '.warning').map((w) => w.textContent).join(' ')).not.toContain('out of memory');
  });

  it('a cancel while the drawing arrives keeps the parts already shown, says so, and leaves the lesson idle', async () => {
    const { el, worker, job } = await askedFor(3);
    expect(job.type).toBe('draw');
    drawAnswer(worker, job, { segments: 400, chunks: 4, sent: 1, done: false });
    await el.updateComplete;
    expect(el.busy).toBe(true);
    $<HTMLButtonElement>(el, '.figure-busy .cancel').click();
    expect(worker.asked.at(-1)).toEqual({ type: 'cancel', id: job.id });
    // The worker stops before its second chunk and says the job is over.
    worker.reply({ type: 'done', id: job.id, cancelled: true });
    await settle(el);
    expect(el.busy).toBe(false);
    expect($(el, '.stopped').textContent).toBe('Drawing stopped: 1 of its 4 parts are shown.');
    const objects = el.scene.figure!.scene.children.filter((o) => typeof o.userData.offset === 'number');
    expect(objects.map((o) => o.userData.offset)).toEqual([0]);
    expect(el.steps).toBe(3); // the derivation had finished: nothing to trim
  });

  it('a cancel before any part of the drawing arrived clears the old drawing rather than show it under the new summary', async () => {
    const { el, worker, job } = await askedFor(3, { settled: true });
    drawAnswer(worker, job, { segments: 300, chunks: 3, sent: 0, done: false });
    await el.updateComplete;
    el.cancel();
    worker.reply({ type: 'done', id: job.id, cancelled: true });
    await settle(el);
    expect(el.busy).toBe(false);
    expect($(el, '.stopped').textContent).toBe('Drawing stopped: 0 of its 3 parts are shown.');
    expect(el.scene.figure!.scene.children.filter((o) => typeof o.userData.offset === 'number')).toEqual([]);
  });
});

describe('hostile input (issue 17)', () => {
  it('a 10 MB paste into the grammar is refused at once with the limit, and the grammar stays', async () => {
    const el = await lesson();
    const editor = $<HTMLTextAreaElement>(el, '#grammar');
    const before = editor.value;
    const data = new DataTransfer();
    data.setData('text/plain', `axiom: ${'F'.repeat(10_000_000)}`);
    const paste = new ClipboardEvent('paste', { clipboardData: data, bubbles: true, cancelable: true });
    editor.dispatchEvent(paste);
    await el.updateComplete;
    expect(paste.defaultPrevented).toBe(true);
    expect($(el, '.too-long').textContent).toMatch(/10,000,\d{3} characters long; it takes at most 20,000\. Nothing was changed\./);
    expect(editor.value).toBe(before);
    expect(el.grammar).toBe(before);
  });

  it('text that lands in the editor some other way (a drop) is refused the same way before it is read', async () => {
    const el = await lesson();
    const editor = $<HTMLTextAreaElement>(el, '#grammar');
    const before = editor.value;
    editor.value = `axiom: F\n${'F -> FF\n'.repeat(5000)}`;
    editor.dispatchEvent(new Event('input', { bubbles: true }));
    await el.updateComplete;
    expect($(el, '.too-long').textContent).toMatch(/40,00\d characters long/);
    expect(editor.value).toBe(before);
    expect($$(el, '.gutter span').length).toBeLessThan(20);
  });
});
