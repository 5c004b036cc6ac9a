/**
 * gl-matrix's timed functions, bundled like our own (see bundle.ts): gl-matrix ships no
 * native ES module for Node, so Vitest would otherwise run it through its module runner
 * and charge it ~20 ns a call that no browser build pays.
 */
export { quat, vec3 } from "gl-matrix";
