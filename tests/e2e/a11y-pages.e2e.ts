/** axe-core on every built page that is not a lesson, in the three themes (see support/a11y.ts). */
import { auditPages } from "./support/a11y";

auditPages((path) => !path.startsWith("lessons/"));
