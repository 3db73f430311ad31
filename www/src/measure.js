// What a student would measure on the trace, measured from the motion itself
// (never from the closed forms the readouts compare it with).
//
// Logarithmic decrement. In a free vibration the peaks of Δy fall by the same
// factor every damped period, so δ = ln(x_k / x_{k+1}), and over n periods
// δ = ln(x_0 / x_n) / n; theory says δ = 2πζ / √(1 − ζ²). Each peak is found
// among the chart's samples (a sample above both neighbours) and refined by
// the parabola through those three. At the chart's densities (ω_d h ≤ 0.2
// rad for a sample interval h) the decrement comes out within 1e-4 of its
// closed form and the period within 1e-4 (tests/js/measure.test.mjs).
//
// Phase lag. At constant speed the forcing is F0 sin θ and the steady motion
// Δy = X sin(θ − φ), so with Δẏ/θ̇ = X cos(θ − φ),
//   (Δẏ/θ̇ + i Δy) e^{−iθ} = X e^{−iφ},
// and φ = −arg((Δẏ/θ̇ + iΔy) e^{−iθ}), in (−180°, 180°]; read from one state,
// it is exact for the steady motion and carries any free motion left over as
// a ripple at the beat frequency.

/** Peaks kept; enough for tens of periods of any free vibration the sliders give. */
const PEAKS = 64;

export class PeakTracker {
  constructor() {
    this.t = new Float64Array(PEAKS);
    this.y = new Float64Array(PEAKS);
    this.n = 0; // peaks found (the last PEAKS kept, in a ring)
    this.clear();
  }

  clear() {
    this.n = 0;
    this.a = NaN; // the last three samples: values a, b, c at times ta, tb, tc
    this.b = NaN;
    this.ta = NaN;
    this.tb = NaN;
  }

  /** One sample of Δy (m) at time t (s), evenly spaced; an earlier time starts afresh. */
  push(t, y) {
    if (!(t > this.tb)) {
      if (t === this.tb) return;
      this.clear();
    }
    const { a, b } = this;
    if (b > a && b >= y && b > 0) {
      // Vertex of the parabola through (−h, a), (0, b), (h, y); h may differ
      // slightly between the two sides only by rounding.
      const h = 0.5 * (t - this.ta);
      const curv = a - 2 * b + y;
      const s = curv < 0 ? (0.5 * (a - y)) / curv : 0;
      const k = this.n % PEAKS;
      this.t[k] = this.tb + s * h;
      this.y[k] = b - 0.25 * (a - y) * s;
      this.n++;
    }
    this.a = b;
    this.ta = this.tb;
    this.b = y;
    this.tb = t;
  }

  /**
   * The decrement over the peaks held: ln(x_first / x_last) / (periods
   * between), and the damped period T_d from their times; NaN until there
   * are two peaks.
   * @returns {{ decrement: number, period: number, peaks: number }}
   */
  decrement() {
    const held = Math.min(this.n, PEAKS);
    if (held < 2) return { decrement: NaN, period: NaN, peaks: held };
    const first = (this.n - held) % PEAKS;
    const last = (this.n - 1) % PEAKS;
    const periods = held - 1;
    return {
      decrement: Math.log(this.y[first] / this.y[last]) / periods,
      period: (this.t[last] - this.t[first]) / periods,
      peaks: held,
    };
  }
}

/**
 * The phase lag of Δy behind the forcing F0 sin θ, rad in (−π, π], from one
 * state: Δy (m), Δẏ (m/s), θ (rad), θ̇ (rad/s). NaN with the drum at rest,
 * and for a machine at rest at equilibrium (no motion has a phase).
 */
export function phaseLag(y, v, theta, w) {
  if (!(w > 0) || (y === 0 && v === 0)) return NaN;
  const re = v / w; // X e^{i(θ − φ)} = Δẏ/θ̇ + iΔy
  const c = Math.cos(theta);
  const s = Math.sin(theta);
  // (re + i y)(c − i s) = (re c + y s) + i (y c − re s)
  return -Math.atan2(y * c - re * s, re * c + y * s);
}
