/** axe-core on lessons 5 to 8 (and any later one), in the three themes (see support/a11y.ts). */
import { auditPages } from "./support/a11y";

auditPages((path) => path.startsWith("lessons/") && !/^lessons\/0[1-4]-/u.test(path));
