/** Every slide step of lessons 5–8 fits at 1024×768, 1280×720 and 1920×1080 (see support/deck-fit.ts). */
import { fitLessons } from "./support/deck-fit";

fitLessons((path) => /^lessons\/0[5-8]-/u.test(path));
