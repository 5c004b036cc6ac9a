/** axe-core on lessons 1 to 4, in the three themes (see support/a11y.ts). */
import { auditPages } from "./support/a11y";

auditPages((path) => /^lessons\/0[1-4]-/u.test(path));
