// Starts Debian's Chromium headless through playwright-core (never a downloaded
// browser). The flags keep Chromium off the network: this machine has none.

import fs from 'node:fs';

export const CHROMIUM_PATH = process.env.FUZZBALL_CHROMIUM || '/usr/bin/chromium';

const ARGS = [
  '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
];

// Why the browser cannot be used here, or null when it can.
export async function browserUnavailable() {
  if (!fs.existsSync(CHROMIUM_PATH)) return `${CHROMIUM_PATH} is missing (scripts/setup_viewer.sh installs Debian's chromium)`;
  try {
    await import('playwright-core');
  } catch {
    return 'playwright-core is not installed (run scripts/setup_viewer.sh)';
  }
  return null;
}

// Playwright gives every launch a new, empty profile (--user-data-dir in a
// temporary folder) and removes it on close.
export async function launchChromium() {
  process.env.PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD = '1';
  const { chromium } = await import('playwright-core');
  return chromium.launch({ executablePath: CHROMIUM_PATH, headless: true, args: ARGS });
}
