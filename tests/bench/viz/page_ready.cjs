// How long a frames view page takes to be ready in Debian's chromium (headless): from the
// start of navigation to window.strideView.ready, and the page's own data-parse-and-build time.
//   node page_ready.cjs NODE_DIR PAGE.html
"use strict";
const fs = require("node:fs");
const os = require("node:os");
const path = require("node:path");
const [nodeDir, page] = process.argv.slice(2);
const { chromium } = require("node:module").createRequire(path.join(nodeDir, "package.json"))(
  "playwright-core");
(async () => {
  const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), "stride-chromium-"));
  const context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: "/usr/bin/chromium", headless: true, chromiumSandbox: false,
    args: ["--headless", "--no-sandbox", "--disable-gpu", "--enable-unsafe-swiftshader",
      "--disable-background-networking", "--disable-component-update", "--disable-sync",
      "--no-first-run"],
    viewport: { width: 1000, height: 700 } });
  const tab = context.pages()[0] ?? await context.newPage();
  const start = Date.now();
  await tab.goto("file://" + path.resolve(page));
  await tab.waitForFunction(() => window.strideView && window.strideView.ready, null,
    { timeout: 120000 });
  console.log(`frames view page ready after ${((Date.now() - start) / 1000).toFixed(2)} s`);
  await context.close();
  fs.rmSync(userDataDir, { recursive: true, force: true });
})();
