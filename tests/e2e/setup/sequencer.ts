/**
 * The order in which the two workers take the browser-test files: longest first. Vitest,
 * with no cache of past runs (a clean clone, as CI is), runs the biggest files first, and
 * some of the longest are the smallest files (a11y-lessons-1 is three lines and 70 s): left
 * to the end, one worker would finish a minute before the other. Longest first, the last
 * files are the short ones and both workers end together.
 *
 * The seconds are one CI run's (a clean clone at 4e5f7e7, 2 workers; the a11y files since measured alone); they need only be
 * roughly right. A file not listed counts as DEFAULT_SECONDS.
 */
import { relative } from "node:path";
import { BaseSequencer, type TestSpecification } from "vitest/node";

const SECONDS: Readonly<Record<string, number>> = {
  "tests/e2e/widgets/kit/scene-widget-1.e2e.ts": 123,
  "tests/e2e/deep-links.e2e.ts": 118,
  "tests/e2e/offline.e2e.ts": 109,
  "tests/e2e/widgets/kit/scene-widget-2.e2e.ts": 108,
  "tests/e2e/widgets/slerp-sphere.e2e.ts": 95,
  "tests/e2e/slerp-analysis.e2e.ts": 95,
  "tests/e2e/a11y-lessons-1.e2e.ts": 92,
  "tests/e2e/scorm.e2e.ts": 87,
  "tests/e2e/embed.e2e.ts": 86,
  "tests/e2e/widgets/compose-order.e2e.ts": 86,
  "tests/e2e/widgets/gimbal-lock.e2e.ts": 81,
  "tests/e2e/widgets/rotate-vector.e2e.ts": 79,
  "tests/e2e/a11y-lessons-2.e2e.ts": 77,
  "tests/e2e/pages.e2e.ts": 70,
  "tests/e2e/deck-fit-2.e2e.ts": 69,
  "tests/e2e/deck-fit-1.e2e.ts": 67,
  "tests/e2e/conventions.e2e.ts": 60,
  "tests/e2e/contexts.e2e.ts": 60,
  "tests/e2e/widgets/axis-angle.e2e.ts": 57,
  "tests/e2e/pdf.e2e.ts": 57,
  "tests/e2e/widgets/shortest-arc.e2e.ts": 54,
  "tests/e2e/presentation.e2e.ts": 48,
  "tests/e2e/widgets/exercise-product.e2e.ts": 45,
  "tests/e2e/widgets/quat-calculator.e2e.ts": 41,
  "tests/e2e/a11y-pages.e2e.ts": 39,
  "tests/e2e/described.e2e.ts": 36,
  "tests/e2e/phone.e2e.ts": 33,
  "tests/e2e/widgets/exercise-rotation.e2e.ts": 27,
  "tests/e2e/widgets/complex-plane.e2e.ts": 23,
  "tests/e2e/widgets/exercise-interp.e2e.ts": 21,
  "tests/e2e/closing.e2e.ts": 19,
  "tests/e2e/no-webgl.e2e.ts": 19,
  "tests/e2e/a11y-deck.e2e.ts": 17,
};

/** A new file: somewhere in the middle, neither first nor left to the end. */
const DEFAULT_SECONDS = 60;

export default class LongestFirst extends BaseSequencer {
  override sort(files: TestSpecification[]): Promise<TestSpecification[]> {
    const root = this.ctx.config.root;
    const seconds = (f: TestSpecification): number =>
      SECONDS[relative(root, f.moduleId).split("\\").join("/")] ?? DEFAULT_SECONDS;
    return Promise.resolve([...files].sort((a, b) => seconds(b) - seconds(a)));
  }
}
