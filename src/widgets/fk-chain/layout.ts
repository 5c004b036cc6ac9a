/**
 * The arm's view, where tests/e2e/closing.e2e.ts reads it: the numbers live in
 * src/scene/arm-layout.ts, shared with <ik-ccd>. Delete this file once that test imports
 * them from there.
 */
export { HALF_HEIGHT, LIFT, START_VIEW } from "../../scene/arm-layout";
