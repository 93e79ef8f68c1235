// Synthesized feedback sounds (Web Audio, no files): a dull thud for a punch that lands, a short knock for one a
// guard stops. Silent where the browser has no Web Audio; the context starts on the first sound after a gesture.
type Kind = 'landed' | 'blocked' | 'on you';

let ctx: AudioContext | undefined;

function context(): AudioContext | undefined {
  if (typeof AudioContext === 'undefined') return undefined;
  ctx ??= new AudioContext();
  if (ctx.state === 'suspended') void ctx.resume();
  return ctx;
}

/** A decaying noise burst through a low-pass filter: a thud (landed) or a brighter knock (blocked). */
export function playTouch(kind: Kind): void {
  const ac = context();
  if (!ac) return;
  const durationS = kind === 'blocked' ? 0.06 : 0.14;
  const buffer = ac.createBuffer(1, Math.ceil(ac.sampleRate * durationS), ac.sampleRate);
  const data = buffer.getChannelData(0);
  for (let i = 0; i < data.length; i++) data[i] = (Math.random() * 2 - 1) * (1 - i / data.length) ** 3;
  const source = ac.createBufferSource();
  source.buffer = buffer;
  const filter = ac.createBiquadFilter();
  filter.type = 'lowpass';
  filter.frequency.value = kind === 'blocked' ? 2400 : 500;
  const gain = ac.createGain();
  gain.gain.value = kind === 'on you' ? 1 : 0.7;
  source.connect(filter).connect(gain).connect(ac.destination);
  source.start();
}
