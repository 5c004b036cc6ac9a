/**
 * One fixed seed for every fast-check property, so that `npm test` (and CI) checks the same
 * thousands of cases each time and a pass means the same thing on every machine. To explore
 * new cases, run `FC_SEED=random npm run test:unit`, or `FC_SEED=<n>` to replay a failure
 * (fast-check prints the seed it failed with).
 */
import fc from "fast-check";

const chosen = process.env.FC_SEED;
if (chosen !== "random") {
  const seed = chosen === undefined || chosen === "" ? 20261214 : Number(chosen);
  if (!Number.isInteger(seed)) throw new Error(`FC_SEED must be an integer or "random", not ${chosen}`);
  fc.configureGlobal({ seed });
}
