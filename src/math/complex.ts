/**
 * Complex numbers z = re + im·i, with i² = −1: the lecture's model of rotations in the
 * plane. Multiplying by a complex number of modulus 1 rotates the plane (lesson 1).
 */
export interface Complex {
  readonly re: number;
  readonly im: number;
}

export function complex(re: number, im: number): Complex {
  return { re, im };
}

export const ONE: Complex = Object.freeze(complex(1, 0));
export const I: Complex = Object.freeze(complex(0, 1));

/** (a + bi) + (c + di) = (a + c) + (b + d)i */
export function add(z: Complex, w: Complex): Complex {
  return complex(z.re + w.re, z.im + w.im);
}

export function sub(z: Complex, w: Complex): Complex {
  return complex(z.re - w.re, z.im - w.im);
}

/** (a + bi)(c + di) = (ac − bd) + (ad + bc)i */
export function mul(z: Complex, w: Complex): Complex {
  return complex(z.re * w.re - z.im * w.im, z.re * w.im + z.im * w.re);
}

export function scale(z: Complex, s: number): Complex {
  return complex(z.re * s, z.im * s);
}

/** (a + bi)* = a − bi */
export function conj(z: Complex): Complex {
  return complex(z.re, -z.im);
}

/** |z| = √(a² + b²), by Math.hypot so that it neither overflows nor underflows. */
export function abs(z: Complex): number {
  return Math.hypot(z.re, z.im);
}

/**
 * The argument of z in (−π, π]. Math.atan2 returns −π for a −0 imaginary part, so
 * conj(−1) = −1 − 0i would get −π, and it rounds to −π for a tiny negative imaginary part
 * too; both are the direction π. arg(0) is 0 by convention.
 */
export function arg(z: Complex): number {
  if (z.im === 0) return z.re < 0 ? Math.PI : 0;
  const a = Math.atan2(z.im, z.re);
  return a === -Math.PI ? Math.PI : a;
}

/** r e^{iθ} = r cos θ + i r sin θ: the polar form A e^{iθ} of the slides. */
export function fromPolar(r: number, theta: number): Complex {
  return complex(r * Math.cos(theta), r * Math.sin(theta));
}

/** e^{iθ} = cos θ + i sin θ (Euler's formula): the unit complex number at angle θ. */
export function expi(theta: number): Complex {
  return complex(Math.cos(theta), Math.sin(theta));
}

/** z / w. Throws a RangeError for w = 0. */
export function div(z: Complex, w: Complex): Complex {
  const d = w.re * w.re + w.im * w.im;
  if (d === 0) throw new RangeError("division by the complex number 0");
  return complex((z.re * w.re + z.im * w.im) / d, (z.im * w.re - z.re * w.im) / d);
}
