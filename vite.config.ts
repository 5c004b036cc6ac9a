import { defineConfig } from "vite";
import { coursePlugin } from "./src/content/vite-plugin";

export default defineConfig({
  // Relative URLs everywhere, so that the built site works from any sub-path: an LMS
  // unpacks a course wherever it likes.
  base: "./",
  server: { port: 5173, strictPort: true },
  // Sourcemaps would double what an LMS package carries, for no reader's benefit.
  build: { target: "es2022", sourcemap: false },
  plugins: [coursePlugin()],
});
