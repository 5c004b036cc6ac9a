import { defineConfig } from "vite";

export default defineConfig({
  // Relative URLs everywhere, so that the built site works from any sub-path: an LMS
  // unpacks a course wherever it likes.
  base: "./",
  server: { port: 5173, strictPort: true },
  build: { target: "es2022", sourcemap: true },
});
