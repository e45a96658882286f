// The console in a real browser (issue 13): headless Debian chromium driven by playwright-core
// opens dock-console's page while a real-time run goes on, and asserts from the page itself that
// the dictionary lists every topic with units, that the gap p = x2 - x3 arrives live and closes
// toward contact, that the verdict shown is the run's, and that the default display opened; and
// that it did all this under the console's Content-Security-Policy: no violation was reported.
// The run starts once the page is up (a loaded machine may take seconds to start chromium).
// usage: node console_browser.mjs URL SCREENSHOT.png SUMMARY.json TIMEOUT_S LAUNCH-COMMAND...
import { chromium } from 'playwright-core';
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

const [url, shot, summaryPath, timeoutS, ...launch] = process.argv.slice(2);
const deadline = Date.now() + Number(timeoutS) * 1000;
function fail(msg) { throw new Error(msg); }
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'dock-console-chromium-'));
// a fresh profile (playwright's persistent context is how it takes --user-data-dir)
const browser = await chromium.launchPersistentContext(profile, {
  executablePath: '/usr/bin/chromium', headless: true, viewport: { width: 1600, height: 1000 },
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
         '--disable-background-networking', '--disable-component-update', '--disable-sync']
});
try {
  const page = await browser.newPage();
  page.on('pageerror', (e) => console.error('page error: ' + e.message));
  // the console's Content-Security-Policy must let the page work: every violation is recorded
  await page.addInitScript(() => {
    window.cspViolations = [];
    document.addEventListener('securitypolicyviolation', (e) =>
      window.cspViolations.push(`${e.violatedDirective} blocked ${e.blockedURI || '(inline)'} at ${e.sourceFile}:${e.lineNumber}`));
  });
  const t0 = Date.now();
  const at = () => ((Date.now() - t0) / 1000).toFixed(1) + ' s: ';
  const answer = await page.goto(url);
  const csp = answer.headers()['content-security-policy'] || '';
  if (!csp.includes("frame-ancestors 'none'") || answer.headers()['x-content-type-options'] !== 'nosniff')
    fail(`the page came without its security headers: CSP '${csp}'`);
  await page.waitForFunction(() => window.DockConsole && window.DockConsole.dictionary && window.DockConsole.status,
                             null, { timeout: 30000 });

  // the dictionary, as the page has it: every topic of the stack, every field with a unit
  const dict = await page.evaluate(() => window.DockConsole.dictionary);
  const topics = dict.topics.map((t) => t.name);
  for (const t of ['ScenarioParams', 'ApproachPlan', 'ThrustCommand', 'ActuatorCommand', 'ProbeSensor', 'LatchSensor',
                   'RelNavSensor', 'PlantTruth', 'LatchStatus', 'ComponentHealth', 'FaultReport'])
    if (!topics.includes(t)) fail('the dictionary has no topic ' + t);
  const unitless = dict.topics.flatMap((t) => t.fields).filter((f) => !f.unit);
  if (unitless.length) fail('fields without a unit: ' + unitless.map((f) => f.key).join(' '));
  const p = dict.topics.find((t) => t.name === 'LatchSensor').fields.find((f) => f.key === 'LatchSensor.p');
  if (!p || p.unit !== 'm') fail('LatchSensor.p is not in metres: ' + JSON.stringify(p));
  console.log(at() + `dictionary: ${topics.length} topics, ${dict.topics.flatMap((t) => t.fields).length} points, all with units`);

  // the default display opened on its own, with its panels
  await page.waitForSelector('text=Probe-latch gap', { timeout: 30000 });
  await page.waitForSelector('text=Impacts and verdict', { timeout: 30000 });

  const run = spawn(launch[0], launch.slice(1), { stdio: ['ignore', 'inherit', 'inherit'] });
  const ended = new Promise((resolve) => run.on('exit', (code, sig) => resolve(sig ? 128 : code)));

  // live: every LatchSensor sample the page receives, with its step
  await page.evaluate(() => {
    window.gapSeen = [];
    window.DockConsole.taps.push((d) => {
      if (d.topic === 'LatchSensor') window.gapSeen.push({ step: d.values['LatchSensor.step'], p: d.values['LatchSensor.p'] });
    });
  });
  const late = new Promise((r) => setTimeout(r, Math.max(0, deadline - Date.now()), 'timeout').unref());
  const status = await Promise.race([ended, late]);
  if (status === 'timeout') run.kill('SIGTERM');
  if (status !== 0) fail('dock-launch: ' + (status === 'timeout' ? 'no end in time (stopped)' : 'exit status ' + status));

  // the gap p = x2 - x3 arrived live, closing toward contact, and is the recorded trajectory's
  const seen = await page.evaluate(() => window.gapSeen);
  const rows = fs.readFileSync(path.join(path.dirname(summaryPath), 'trajectory.csv'), 'utf8').trim().split('\n');
  const col = rows[0].split(',');
  const ix2 = col.indexOf('x2'), ix3 = col.indexOf('x3');
  for (const s of seen) {
    const r = rows[s.step + 1].split(',');
    const gap = Number(r[ix2]) - Number(r[ix3]);
    if (Math.abs(gap - s.p) > 1e-12) fail(`step ${s.step}: the page got p = ${s.p}, the trajectory has x2 - x3 = ${gap}`);
  }
  const contact = seen.findIndex((s) => s.p >= 0);
  const before = seen.slice(0, contact < 0 ? seen.length : contact);
  if (before.length < 10) fail(`the gap did not arrive live before contact: ${seen.length} samples, ${before.length} before it`);
  for (let i = 1; i < before.length; i++)
    if (!(before[i].p > before[i - 1].p && before[i].step > before[i - 1].step)) fail('the gap x2 - x3 did not close: ' + JSON.stringify(before.slice(i - 1, i + 1)));
  console.log(at() + `live: ${seen.length} samples of p, ${before.length} before contact, closing from ${before[0].p.toFixed(3)} m; each equals the trajectory's x2 - x3`);

  // the verdict shown at the end is the run's
  let verdict = null;
  if (!fs.existsSync(summaryPath)) fail('the run did not end in time: no ' + summaryPath);
  const want = JSON.parse(fs.readFileSync(summaryPath, 'utf8')).verdict;
  while (Date.now() < deadline) {
    verdict = await page.evaluate(() => (window.DockConsole.values['LatchStatus.verdict_name'] || {}).value);
    if (verdict === want) break;
    await sleep(250);
  }
  if (verdict !== want) fail(`the page shows the verdict ${verdict}, the run's is ${want}`);
  if (!(await page.waitForSelector('text=' + want, { timeout: 10000 }).catch(() => null)))
    fail('the verdict is not on the display');
  console.log(at() + 'verdict on the display: ' + want);
  const violations = await page.evaluate(() => window.cspViolations);
  if (violations.length) fail(`${violations.length} Content-Security-Policy violations: ${violations.slice(0, 5).join('; ')}`);
  console.log(at() + 'no Content-Security-Policy violation (' + csp.split(';').length + ' directives)');
  await sleep(1500); // the plots draw their last points
  await page.screenshot({ path: shot });
  console.log('screenshot ' + shot);
} catch (e) {
  console.error('console_browser: FAIL: ' + e.message);
  process.exitCode = 1;
} finally {
  await browser.close();
  fs.rmSync(profile, { recursive: true, force: true });
}
