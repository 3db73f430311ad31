// The run's record for the CSV download: every chart sample since the last
// reset, up to MAX_ROWS rows: 153 600, which is 10 min 40 s of simulated
// time at the densest chart sampling (1200 samples per 5 s window, at time
// scale 1) and longer in slow motion. Past the limit the oldest block of
// CHUNK rows is dropped (its storage reused, so a long run allocates nothing
// more) and the file's header says where the rows start. Rows are stored as
// the simulation recorded them, f64; tools/csv.js writes them (loaded when a
// download is asked for). Also kept: the parameters at the start and each
// change made mid-run, with its time.

/** Columns per row: t, Δy, F_floor, forcing, θ̇, X, and the comparison's Δy and F_floor. */
export const WIDTH = 8;
export const CHUNK = 3072;
export const MAX_ROWS = 50 * CHUNK;

export class RunRecord {
  constructor() {
    /** @type {Float64Array[]} */ this.chunks = [];
    this.rows = 0; // rows held
    this.dropped = 0; // rows dropped from the start
    this.lastT = -Infinity;
    /** Parameters at the start of the run, then each mid-run change: [t, changed keys → values]. */
    this.initial = /** @type {Record<string, number> | null} */ (null);
    /** @type {[number, Record<string, number>][]} */ this.changes = [];
    this.latest = /** @type {Record<string, number> | null} */ (null);
    this.compared = false; // some row has the comparison's values
    /** The comparison those values came from, as last shown (kept when it goes). @type {{label: string, params: Record<string, number>} | null} */
    this.compare = null;
  }

  clear() {
    this.compared = false;
    this.rows = 0;
    this.dropped = 0;
    this.lastT = -Infinity;
    this.initial = null;
    this.changes.length = 0;
    this.latest = null;
  }

  /**
   * One sample. The same time again (a new sampling grid that also has the
   * present instant) is the same row, kept once; an earlier time is a new
   * run, which starts a new record.
   */
  push(t, dy, floor, forcing, speed, theory, cmpDy = NaN, cmpFloor = NaN) {
    if (t === this.lastT) {
      // Taken again (a comparison that started at this instant may come with it).
      if (cmpDy === cmpDy && this.rows) {
        const k = this.rows - 1;
        const c = this.chunks[Math.floor(k / CHUNK)];
        c[(k % CHUNK) * WIDTH + 6] = cmpDy;
        c[(k % CHUNK) * WIDTH + 7] = cmpFloor;
        this.compared = true;
      }
      return;
    }
    if (!(t > this.lastT)) this.restart();
    this.lastT = t;
    const k = this.rows % CHUNK;
    if (k === 0) this.grow();
    const c = this.chunks[Math.floor(this.rows / CHUNK)];
    const o = k * WIDTH;
    c[o] = t;
    c[o + 1] = dy;
    c[o + 2] = floor;
    c[o + 3] = forcing;
    c[o + 4] = speed;
    c[o + 5] = theory;
    c[o + 6] = cmpDy;
    c[o + 7] = cmpFloor;
    this.compared ||= cmpDy === cmpDy; // not NaN
    this.rows++;
  }

  /** A reset: the rows go, and the parameters now are the new run's start. */
  restart() {
    const p = this.latest;
    this.clear();
    this.initial = p;
    this.latest = p;
  }

  /** Room for CHUNK more rows: a new chunk, or past the limit the oldest one, reused. */
  grow() {
    const full = Math.floor(this.rows / CHUNK);
    if (this.rows >= MAX_ROWS) {
      const oldest = /** @type {Float64Array} */ (this.chunks.shift());
      this.chunks.push(oldest);
      this.rows -= CHUNK;
      this.dropped += CHUNK;
    } else if (this.chunks.length <= full) {
      this.chunks.push(new Float64Array(CHUNK * WIDTH));
    }
  }

  /**
   * The parameters now (a copy is kept). Called on every change: the first
   * call of a run gives its starting values, later ones are listed as
   * changes at time `t`, by the keys whose values differ.
   * @param {number} t @param {Record<string, number>} params
   */
  noteParams(t, params) {
    const prev = this.latest;
    this.latest = { ...params };
    if (!this.initial || this.rows === 0) {
      this.initial = this.latest;
      this.changes.length = 0;
      return;
    }
    /** @type {Record<string, number>} */
    const diff = {};
    for (const k of Object.keys(params)) if (!prev || !Object.is(prev[k], params[k])) diff[k] = params[k];
    if (Object.keys(diff).length) this.changes.push([t, diff]);
  }

  /** The k-th held row's column `c`. */
  value(k, c) {
    return this.chunks[Math.floor(k / CHUNK)][(k % CHUNK) * WIDTH + c];
  }
}

