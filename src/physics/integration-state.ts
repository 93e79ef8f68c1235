// A simulation's whole integration state (mjSTATE_INTEGRATION), copied out and restored exactly: Sim β's rollouts
// start from Sim α's.
import type { MjData, MjModel } from '@mujoco/mujoco';
import type { Mujoco } from './load-mujoco';

export class IntegrationState {
  private readonly spec: number;
  private readonly buffer: InstanceType<Mujoco['DoubleBuffer']>;

  constructor(
    private readonly mj: Mujoco,
    private readonly model: MjModel,
    private readonly data: MjData,
  ) {
    this.spec = mj.mjtState.mjSTATE_INTEGRATION.value;
    this.buffer = new mj.DoubleBuffer(mj.mj_stateSize(model, this.spec));
  }

  /** How many numbers the state has. */
  get size(): number {
    return this.buffer.GetElementCount();
  }

  /** The current state, copied out. */
  get(): Float64Array {
    this.mj.mj_getState(this.model, this.data, this.buffer, this.spec);
    return Float64Array.from(this.buffer.GetView() as Float64Array);
  }

  set(state: Float64Array): void {
    if (state.length !== this.size) throw new Error(`state has ${state.length} numbers, the model needs ${this.size}`);
    this.mj.mj_setState(this.model, this.data, state as unknown as number[], this.spec);
    // Positions for readers, without mj_forward, which would overwrite the restored solver warm start.
    this.mj.mj_kinematics(this.model, this.data);
    this.mj.mj_comPos(this.model, this.data);
    this.mj.mj_comVel(this.model, this.data);
  }

  dispose(): void {
    this.buffer.delete();
  }
}
