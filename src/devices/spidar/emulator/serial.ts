// A fake navigator.serial with one emulated SPIDAR-H behind it: requestPort needs a user gesture and
// the port must pass the filters (the "chooser" picks it), getPorts lists granted ports that are plugged
// in, and connect/disconnect events reach navigator.serial as they bubble there in Web Serial.
import { portMatches, type SerialLike, type SerialPortFilter } from '../web-serial';
import type { EmulatedSerialPort } from './port';

export class EmulatedSerial extends EventTarget implements SerialLike {
  private granted = false;

  constructor(readonly port: EmulatedSerialPort) {
    super();
    port.onPlug = (type) => {
      // Web Serial fires these at the port and they bubble here; listeners find the port with getPorts().
      if (this.granted) this.dispatchEvent(new Event(type));
    };
  }

  requestPort(options?: { filters?: SerialPortFilter[] }): Promise<EmulatedSerialPort> {
    // As in Web Serial a refusal is a rejection: the executor runs at once, as an async body would, and a throw in
    // it rejects the promise.
    return new Promise((resolve) => resolve(this.requestPortNow(options)));
  }

  private requestPortNow(options?: { filters?: SerialPortFilter[] }): EmulatedSerialPort {
    const activation = (globalThis.navigator as Navigator | undefined)?.userActivation;
    if (activation && !activation.isActive)
      throw new DOMException('Must be handling a user gesture to show a permission request.', 'SecurityError');
    if (!this.port.plugged || !portMatches(this.port.getInfo(), options?.filters ?? []))
      throw new DOMException('No port selected by the user.', 'NotFoundError');
    this.granted = true;
    return this.port;
  }

  getPorts(): Promise<EmulatedSerialPort[]> {
    return Promise.resolve(this.granted && this.port.plugged ? [this.port] : []);
  }
}
