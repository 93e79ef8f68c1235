// The haptic worker: the SPIDAR-H host (serial I/O, session, driver, FORCE) off the page's main thread, so a page
// that draws a few frames a second (or stalls) does not starve the device. It sends FORCE on its own beat from the
// latest contacts the page posted after its Sim α steps, faded when they grow stale (stale-force.ts), and posts the
// status, the avatar's hand targets and the messages back. Web Serial: the page's Connect calls requestPort (the
// user gesture), the worker finds the granted port with getPorts by its USB ids. With device=emulated the port is
// emulated here and its cable is a MessagePort to the device's own worker.
import type { Side } from '../body/roles';
import type { Vec3 } from '../math/vec';
import { seededRandom } from '../math/random';
import { startCadence } from '../devices/spidar/cadence';
import { CalibrationError } from '../devices/spidar/calibration';
import { EmulatedSerialPort } from '../devices/spidar/emulator/port';
import { EmulatedSerial } from '../devices/spidar/emulator/serial';
import { SpidarHost, type SpidarHostSettings } from '../devices/spidar/host';
import { labelOf } from '../devices/spidar/labels';
import type { SerialLike } from '../devices/spidar/web-serial';
import { CableWire, GrantedSerial, HapticInput, PageStorage } from '../devices/spidar/worker-host';
import {
  HAPTIC_PERIOD_MS,
  STATUS_PERIOD_MS,
  type HostCall,
  type HostToPage,
  type PageToHost,
} from '../devices/spidar/worker-protocol';

const post = (m: HostToPage) => (self as unknown as Worker).postMessage(m);

let host: SpidarHost | undefined;
let port: EmulatedSerialPort | undefined;
let serial: GrantedSerial | undefined;
let storage: PageStorage | undefined;
let settings: SpidarHostSettings | undefined;
let guard: Record<Side, Vec3> = { right: [0, 0, 0], left: [0, 0, 0] };
const input = new HapticInput();
let lastBeatMs = performance.now();
let lastStatusMs = -Infinity;

function postMirror(): void {
  if (!host) return;
  lastStatusMs = performance.now();
  const h = host;
  const targets = { right: h.source.handTarget('right', 0), left: h.source.handTarget('left', 0) };
  const status = h.status();
  post({
    type: 'mirror',
    mirror: {
      status,
      engaged: h.engaged,
      live: h.live,
      active: h.active,
      calibration: h.calibration(),
      targets,
      openCount: port?.opens ?? 0,
    },
  });
}

/** One beat: FORCE when due (from the page's latest contacts, faded when stale), polls, and the status now and then. */
function beat(): void {
  if (!host) return;
  const now = performance.now();
  host.afterStep(now - lastBeatMs, input.contacts, input.scale(now));
  lastBeatMs = now;
  if (now - lastStatusMs >= STATUS_PERIOD_MS) postMirror();
}

async function call(c: HostCall): Promise<unknown> {
  if (!host) throw new Error('the haptic worker is not ready');
  switch (c.op) {
    case 'connect':
      if (serial) serial.grant = c.grant;
      return host.requestConnect();
    case 'disconnect':
      return host.disconnect();
    case 'calibrate':
      return host.calibrate();
    case 'importCalibration':
      return host.importCalibration(c.json);
    case 'unplug':
      return port?.unplug();
    case 'replug':
      return port?.replug();
    case 'setPortBusy':
      if (port) port.busy = c.busy;
      return undefined;
  }
}

function init(m: Extract<PageToHost, { type: 'init' }>): void {
  settings = m.settings;
  guard = m.guard;
  let inner: SerialLike | undefined = (navigator as Navigator & { serial?: SerialLike }).serial;
  if (m.emulated) {
    port = new EmulatedSerialPort(
      new CableWire(m.emulated.cable),
      m.emulated.info,
      seededRandom(m.emulated.seed ^ 0x5eed),
    );
    inner = new EmulatedSerial(port);
  }
  serial = inner && new GrantedSerial(inner);
  const module = m.module;
  storage = new PageStorage(m.stored, (id, key, value) => post({ type: 'store', id, key, value }));
  host = new SpidarHost({
    serial,
    module: () => Promise.resolve(module),
    clock: () => performance.now(),
    settings: () => settings ?? m.settings,
    storage,
    guardHands: () => guard,
    notify: (text, level) => post({ type: 'notify', text, level }),
    live: (live, message) => {
      post({ type: 'live', live, message });
      postMirror();
    },
    changed: () => queueMicrotask(postMirror),
  });
  host.setVisible(m.visible);
  host.start();
  startCadence(HAPTIC_PERIOD_MS, beat);
}

self.onmessage = (e: MessageEvent<PageToHost>) => {
  const m = e.data;
  if (m.type === 'init') init(m);
  else if (m.type === 'force') {
    input.set(m.contacts, performance.now());
    guard = m.guard;
  } else if (m.type === 'settings') {
    settings = m.settings;
    host?.settingsChanged();
  } else if (m.type === 'visible') host?.setVisible(m.visible);
  else if (m.type === 'stored') storage?.answered(m.id, m.error);
  else
    call(m.call).then(
      (value) => {
        post({ type: 'reply', id: m.id, ok: true, value });
        postMirror();
      },
      (e: unknown) =>
        post({ type: 'reply', id: m.id, ok: false, error: labelOf(e), calibration: e instanceof CalibrationError }),
    );
};
