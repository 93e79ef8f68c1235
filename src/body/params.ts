// Typed access to models/body-params.json (paper Tables 2–5), the single source of truth for the body.
import raw from '../../models/body-params.json';

export type Vec3 = [number, number, number];

export const LINK_NAMES = [
  'head',
  'chest',
  'waist',
  'upper_arm',
  'forearm',
  'hand',
  'thigh',
  'shank',
  'foot',
  'toe',
] as const;
export type LinkName = (typeof LINK_NAMES)[number];

export const JOINT_NAMES = ['waist', 'neck', 'shoulder', 'elbow', 'wrist', 'hip', 'knee', 'ankle', 'toe'] as const;
export type JointName = (typeof JOINT_NAMES)[number];

export interface LinkParams {
  /** Full axis lengths / body height, paper link frame (x left, y up, z forward). */
  axesRatio: Vec3;
  /** Percent of body weight. */
  massPercent: number;
}

export interface DofParams {
  name: string;
  motion: string;
  /** Rotation axis for + in the human frame (x forward, y left, z up), left side. */
  axis: Vec3;
  rangeDeg: [number, number];
  otherSource?: boolean;
}

export interface JointParams {
  child: LinkName;
  table: 3 | 4 | 5;
  dofs: DofParams[];
}

export interface BodyParams {
  links: Record<LinkName, LinkParams>;
  joints: Record<JointName, JointParams>;
}

export const BODY_PARAMS: BodyParams = raw as unknown as BodyParams;
