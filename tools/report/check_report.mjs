// Checks a deformplan report.html in a real headless browser (Debian's chromium driven by
// playwright-core; no browser is downloaded): the page loads from disk without console
// errors, the player's frame count equals the expected one, the slider's frame i shows node
// frame_i, and the body is on screen (enough body-coloured pixels with the body shown, almost
// none with it hidden).
//
// node check_report.mjs REPORT.html EXPECTED_FRAMES [SCREENSHOT.png]
// Exit code 0: passed; 1: a check failed (the reason is printed).
import {chromium} from 'playwright-core';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import {pathToFileURL} from 'node:url';

const [reportPath, expectedText, screenshotPath] = process.argv.slice(2);
const expectedFrames = Number(expectedText);
if (!reportPath || !Number.isInteger(expectedFrames)) {
  console.error('usage: node check_report.mjs REPORT.html EXPECTED_FRAMES [SCREENSHOT.png]');
  process.exit(2);
}

// The body's base colour (0.85, 0.45, 0.25) stays reddish under any light; the ground and
// obstacles are grey or bluish.
function bodyPixels(png, page) {
  return page.evaluate(async (base64) => {
    const image = new Image();
    image.src = 'data:image/png;base64,' + base64;
    await image.decode();
    const canvas = document.createElement('canvas');
    canvas.width = image.width;
    canvas.height = image.height;
    const context = canvas.getContext('2d');
    context.drawImage(image, 0, 0);
    const data = context.getImageData(0, 0, image.width, image.height).data;
    let count = 0;
    for (let k = 0; k < data.length; k += 4) {
      if (data[k] - data[k + 2] > 50 && data[k] - data[k + 1] > 25) ++count;
    }
    return {count, total: image.width * image.height};
  }, png.toString('base64'));
}

const failures = [];
const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'deformplan_report_chromium_'));
// A new empty profile (playwright passes it as --user-data-dir).
const browser = await chromium.launchPersistentContext(profile, {
  executablePath: '/usr/bin/chromium',
  headless: true,
  viewport: {width: 1100, height: 900},
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
         '--disable-background-networking', '--disable-component-update', '--disable-sync',
         '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
try {
  const page = await browser.newPage();
  const errors = [];
  page.on('console', (message) => {
    if (message.type() === 'error') errors.push(message.text());
  });
  page.on('pageerror', (error) => errors.push(String(error)));
  // Nothing may come from the network: the page must be self-contained.
  await page.route(/^(?!file:|data:|blob:)/, (route) => {
    errors.push('network request: ' + route.request().url());
    route.abort();
  });
  await page.goto(pathToFileURL(path.resolve(reportPath)).href);
  await page.waitForFunction(() => window.deformplan && window.deformplan.ready, null,
                             {timeout: 60000});
  const frames = await page.evaluate(() => window.deformplan.frames);
  if (frames !== expectedFrames) failures.push(`frame count ${frames}, expected ${expectedFrames}`);
  for (const i of [0, Math.floor(frames / 2), frames - 1]) {
    const shown = await page.evaluate((k) => {
      window.deformplan.setFrame(k);
      return window.deformplan.visibleFrame();
    }, i);
    if (shown !== i) failures.push(`slider frame ${i} shows node frame ${shown}`);
  }
  const viewer = page.locator('#viewer canvas');
  const withBody = await bodyPixels(await viewer.screenshot(), page);
  if (screenshotPath) await viewer.screenshot({path: screenshotPath});
  await page.evaluate(() => window.deformplan.setBodyVisible(false));
  const withoutBody = await bodyPixels(await viewer.screenshot(), page);
  console.log(`frames ${frames}; body-coloured pixels ${withBody.count} of ${withBody.total} ` +
              `with the body, ${withoutBody.count} without`);
  if (withBody.count < 0.002 * withBody.total)
    failures.push(`only ${withBody.count} body-coloured pixels of ${withBody.total}`);
  if (withoutBody.count > 0.1 * withBody.count)
    failures.push(`${withoutBody.count} body-coloured pixels remain with the body hidden`);
  failures.push(...errors.map((e) => 'console: ' + e));
} finally {
  await browser.close();
  fs.rmSync(profile, {recursive: true, force: true});
}
if (failures.length) {
  for (const f of failures) console.error('FAIL: ' + f);
  process.exit(1);
}
console.log('report page OK');
