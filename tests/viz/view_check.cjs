// Opens a `frames view` page in Debian's chromium (headless, driven by playwright-core from npm,
// pinned in tests/package.json; never a downloaded browser) and checks: no console error, no
// request but the page itself, the page gets ready, the slider moved to a time when the robot
// is on the step shows that time, and the screenshot has the robot's pixels where the robot is
// (the camera follows the base, so the base is at the view's centre) and none once the robot
// layer is switched off.
//   node view_check.cjs NODE_DIR PAGE.html SCREENSHOT.png TIME
"use strict";
const assert = require("node:assert/strict");
const fs = require("node:fs");
const os = require("node:os");
const path = require("node:path");
const zlib = require("node:zlib");

const [nodeDir, page, screenshot, timeArg] = process.argv.slice(2);
const requireTest = require("node:module").createRequire(path.join(nodeDir, "package.json"));
const { chromium } = requireTest("playwright-core");

// A PNG decoder for playwright's screenshots (8-bit RGB or RGBA, not interlaced).
function decodePng(buf) {
  assert.equal(buf.subarray(1, 4).toString(), "PNG");
  let pos = 8, width, height, channels;
  const idat = [];
  while (pos < buf.length) {
    const len = buf.readUInt32BE(pos), type = buf.subarray(pos + 4, pos + 8).toString();
    const body = buf.subarray(pos + 8, pos + 8 + len);
    if (type === "IHDR") {
      width = body.readUInt32BE(0);
      height = body.readUInt32BE(4);
      assert.equal(body[8], 8, "bit depth");
      assert.equal(body[12], 0, "interlace");
      channels = { 2: 3, 6: 4 }[body[9]];
      assert.ok(channels, "colour type");
    } else if (type === "IDAT") {
      idat.push(body);
    }
    pos += 12 + len;
  }
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = width * channels, out = Buffer.alloc(height * stride);
  for (let y = 0; y < height; ++y) {
    const filter = raw[y * (stride + 1)];
    const line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let x = 0; x < stride; ++x) {
      const a = x >= channels ? out[y * stride + x - channels] : 0;
      const b = y > 0 ? out[(y - 1) * stride + x] : 0;
      const c = x >= channels && y > 0 ? out[(y - 1) * stride + x - channels] : 0;
      let v = line[x];
      if (filter === 1) v += a;
      else if (filter === 2) v += b;
      else if (filter === 3) v += (a + b) >> 1;
      else if (filter === 4) {
        const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
        v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      out[y * stride + x] = v & 255;
    }
  }
  return { width, height, channels, data: out };
}

// Pixels of the robot's magenta (0xd03088 lit: red and blue well above green) in a box.
function robotPixels(png, cx, cy, half) {
  let n = 0;
  for (let y = Math.max(0, cy - half); y < Math.min(png.height, cy + half); ++y) {
    for (let x = Math.max(0, cx - half); x < Math.min(png.width, cx + half); ++x) {
      const i = (y * png.width + x) * png.channels;
      const r = png.data[i], g = png.data[i + 1], b = png.data[i + 2];
      if (r > 90 && b > 50 && r > 1.6 * g && b > 1.2 * g) ++n;
    }
  }
  return n;
}

async function main() {
  const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), "stride-chromium-"));
  const context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: "/usr/bin/chromium",
    headless: true,
    chromiumSandbox: false,
    args: ["--headless", "--no-sandbox", "--disable-gpu", "--enable-unsafe-swiftshader",
      "--disable-background-networking", "--disable-component-update", "--disable-sync",
      "--no-first-run"],
    viewport: { width: 1000, height: 700 },
  });
  try {
    const tab = context.pages()[0] ?? await context.newPage();
    const errors = [], requests = [];
    const url = "file://" + path.resolve(page);
    tab.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
    tab.on("pageerror", (e) => errors.push(String(e)));
    tab.on("request", (r) => { if (r.url() !== url) requests.push(r.url()); });
    await tab.goto(url);
    await tab.waitForFunction(() => window.strideView && window.strideView.ready,
      null, { timeout: 60000 });

    const wanted = parseFloat(timeArg);
    const times = await tab.evaluate(() => window.strideView.times);
    assert.ok(times.length > 10, "samples in the page");
    let k = 0;
    while (k + 1 < times.length && times[k + 1] <= wanted) ++k;
    // Move the slider as a user does: set its value and send the input event.
    await tab.$eval("#slider", (el, value) => {
      el.value = String(value);
      el.dispatchEvent(new Event("input", { bubbles: true }));
    }, k);
    const clock = await tab.textContent("#clock");
    assert.equal(clock, `t = ${times[k].toFixed(3)} s`);

    const canvas = await tab.$("canvas");
    const box = await canvas.boundingBox();
    const base = await tab.evaluate((k) => window.strideView.base(k), k);
    const at = await tab.evaluate((b) => window.strideView.project(b[0], b[1], b[2]), base);
    const cx = Math.round(box.x + box.width / 2), cy = Math.round(box.y + box.height / 2);
    assert.ok(Math.abs(at[0] - cx) < 3 && Math.abs(at[1] - cy) < 3,
      `the camera follows the base: base drawn at ${at}, view centre ${cx},${cy}`);
    const png = decodePng(await tab.screenshot({ path: screenshot }));
    const near = robotPixels(png, cx, cy, 90);
    const corners = robotPixels(png, 60, 60, 50) + robotPixels(png, png.width - 60, 60, 50);
    await tab.click("#show-robot");
    const hidden = robotPixels(decodePng(await tab.screenshot()), cx, cy, 90);
    console.log(`t = ${times[k]} s: robot pixels around the base ${near}, in the top corners ` +
      `${corners}, with the robot hidden ${hidden}`);
    assert.ok(near > 1500, "the robot is drawn around its base");
    assert.ok(corners < 20, "no robot colour far from the robot");
    assert.ok(hidden < near / 20, "the robot's pixels go with the robot layer");
    assert.deepEqual(errors, [], "console errors");
    assert.deepEqual(requests, [], "requests besides the page");
  } finally {
    await context.close();
    fs.rmSync(userDataDir, { recursive: true, force: true });
  }
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
