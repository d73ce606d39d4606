// The browser IDE is built into dist/, which the service serves at / (backend/app.py).
// `npm run dev` serves it with hot reload and forwards the API and the websockets to a service
// on 127.0.0.1:8000 (`make run`). `npm test` runs the unit tests (vitest, src/**/*.test.ts).
import react from "@vitejs/plugin-react";
import { defineConfig } from "vitest/config";

export default defineConfig({
  plugins: [react()],
  build: { outDir: "dist", emptyOutDir: true, chunkSizeWarningLimit: 2000 },
  css: { modules: { localsConvention: "camelCaseOnly" } },
  server: {
    proxy: {
      "/api": "http://127.0.0.1:8000",
      "/ws": { target: "ws://127.0.0.1:8000", ws: true },
    },
  },
  test: { include: ["src/**/*.test.ts", "src/**/*.test.tsx"], environment: "node" },
});
