// Typed-array views into the WASM heap of the mjData fields a Sim reads and writes every step.
import type { MjData } from '@mujoco/mujoco';

export interface DataArrays {
  xipos: Float64Array;
  xpos: Float64Array;
  xquat: Float64Array;
  cvel: Float64Array;
  subtreeCom: Float64Array;
  xfrc: Float64Array;
  ctrl: Float64Array;
  qpos: Float64Array;
  qvel: Float64Array;
  qfrcBias: Float64Array;
  geomXpos: Float64Array;
  geomXmat: Float64Array;
  userdata: Float64Array;
}

export class DataViews {
  private views: DataArrays;

  constructor(private readonly data: MjData) {
    this.views = this.acquire();
  }

  /** The views, taken again when the WASM heap has grown (which leaves the old ones stale, of length 0). */
  get current(): DataArrays {
    if (this.views.xipos.length === 0) this.views = this.acquire();
    return this.views;
  }

  private acquire(): DataArrays {
    const d = this.data;
    return {
      xipos: d.xipos as Float64Array,
      xpos: d.xpos as Float64Array,
      xquat: d.xquat as Float64Array,
      cvel: d.cvel as Float64Array,
      subtreeCom: d.subtree_com as Float64Array,
      xfrc: d.xfrc_applied as Float64Array,
      ctrl: d.ctrl as Float64Array,
      qpos: d.qpos as Float64Array,
      qvel: d.qvel as Float64Array,
      qfrcBias: d.qfrc_bias as Float64Array,
      geomXpos: d.geom_xpos as Float64Array,
      geomXmat: d.geom_xmat as Float64Array,
      userdata: d.userdata as Float64Array,
    };
  }
}
