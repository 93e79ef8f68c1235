// The emulated SPIDAR-H as a machine of its own (device=emulated in real time): the device core ticks once per
// millisecond of wall time on this worker's beat, whatever the page is doing, and its serial bytes go over a cable
// (a MessagePort) to the haptic worker. The page gets a record of it (frames received, grips, flags) for
// rvh.spidar.emulator, and sends the test hooks here.
import type { Vec3 } from '../math/vec';
import { startCadence } from '../devices/spidar/cadence';
import { EmulatedSpidar } from '../devices/spidar/emulator/device';
import { CableInbox, RealTimeTicks, type CableChunk } from '../devices/spidar/emulator/real-time';
import { MIRROR_PERIOD_MS, type DeviceToPage, type PageToDevice } from '../devices/spidar/worker-protocol';

/** The device loop's beat, ms: the ticks owed since the last (one per ms of wall time) run at each. */
const DEVICE_BEAT_MS = 2;

const post = (m: DeviceToPage) => (self as unknown as Worker).postMessage(m);

let device: EmulatedSpidar | undefined;
let sent = 0;
const ticks = new RealTimeTicks();
const inbox = new CableInbox();

function postMirror(d: EmulatedSpidar): void {
  const fresh = Math.min(d.logged - sent, d.received.length);
  const frames = fresh > 0 ? d.received.slice(d.received.length - fresh) : [];
  sent = d.logged;
  post({
    type: 'mirror',
    mirror: {
      deviceTimeMs: d.nowUs / 1000,
      grips: d.grips.map((g) => [...g]),
      flags: d.flags && { ...d.flags },
      tensions: d.tensions(),
      achieved: d.achievedForces(),
      frames,
    },
  });
}

async function init(m: Extract<PageToDevice, { type: 'init' }>): Promise<void> {
  const d = await EmulatedSpidar.create(m.module, m.deviceId, m.seed);
  const origin = m.pageOriginMs;
  d.wallMs = () => performance.timeOrigin + performance.now() - origin;
  const cable = m.cable;
  d.toHost = (bytes) => cable.postMessage(bytes, [bytes.buffer]);
  cable.onmessage = (e: MessageEvent<CableChunk>) => inbox.push(e.data);
  device = d;
  post({ type: 'ready', home: d.info.home.map((h) => [h[0], h[1], h[2]]) });
  let lastMirrorMs = performance.now();
  startCadence(DEVICE_BEAT_MS, () => {
    const n = ticks.due(performance.now());
    for (let i = n - 1; i >= 0; i--) {
      for (const bytes of inbox.due(performance.timeOrigin + ticks.wallMs - i)) d.fromHost(bytes);
      d.tick();
    }
    if (performance.now() - lastMirrorMs >= MIRROR_PERIOD_MS) {
      lastMirrorMs = performance.now();
      postMirror(d);
    }
  });
}

let follow: (Vec3 | undefined)[] = [];

self.onmessage = (e: MessageEvent<PageToDevice>) => {
  const m = e.data;
  if (m.type === 'init') {
    void init(m);
    return;
  }
  const d = device;
  if (!d) return;
  if (m.type === 'moveGrip') d.moveGrip(m.hand, m.p);
  else if (m.type === 'follow') {
    follow = m.grips;
    d.follow ??= (hand) => follow[hand];
  } else if (m.type === 'garbage') d.injectGarbage(m.bytes, m.direction);
  else if (m.type === 'firmware') d.firmwareVersion = m.version;
  else {
    for (const bytes of inbox.due()) d.fromHost(bytes);
    for (let i = 0; i < m.ms; i++) d.tick();
    postMirror(d);
    post({ type: 'advanced', id: m.id });
  }
};
