// Closed-form Δy(t) for constant drum speed, written independently of the Rust
// code so that the JS-level checks and the Node benchmark have their own
// reference. Underdamped machines only (ζ < 1), which is every case they use.
//
//   m Δÿ + c Δẏ + k Δy = F0 sin ωt,  F0 = m_c e ω²
//   Δy = Im(F0 e^{iωt} / (k − mω² + icω)) + e^{−σt}(u0 cos ω_d t + (v0 + σu0)/ω_d sin ω_d t)

export function constantSpeedDisplacement(p, t) {
  const m = p.washerMass + p.drumMass + p.clothesMass;
  const { stiffness: k, damping: c, drumSpeed: w } = p;
  const f0 = p.clothesMass * p.eccentricity * w * w;
  const re = k - m * w * w;
  const im = c * w;
  const d = re * re + im * im;
  const [gRe, gIm] = [(f0 * re) / d, (-f0 * im) / d];
  const part = (t) => gRe * Math.sin(w * t) + gIm * Math.cos(w * t);
  const partRate = (t) => w * (gRe * Math.cos(w * t) - gIm * Math.sin(w * t));
  const sigma = c / (2 * m);
  const wd = Math.sqrt(k / m - sigma * sigma);
  if (!(wd > 0)) throw new Error("closed form here is for underdamped machines only");
  const u0 = (p.initialDisplacement ?? 0) - part(0);
  const v0 = (p.initialVelocity ?? 0) - partRate(0);
  const free = Math.exp(-sigma * t) * (u0 * Math.cos(wd * t) + ((v0 + sigma * u0) / wd) * Math.sin(wd * t));
  return part(t) + free;
}
