// The selection codes of the server's state (doc/studio.md, "state") and the colours that show
// them on the surface, the brush, the groups' markers and the legend.
import * as THREE from 'three';

// Colours: the region outside the ROI, the fixed ring (outside the ROI, next to it: the boundary
// condition), the ROI, and one colour per control group.
export const COLOUR_OUTSIDE = new THREE.Color('#aeb4be');
export const COLOUR_FIXED = new THREE.Color('#5a78a8');
export const COLOUR_ROI = new THREE.Color('#e8b931');
const GROUP_COLOURS = ['#e4572e', '#2fb36d', '#9b5de5', '#00a6d6', '#f15bb5', '#ff9f1c', '#7fb800', '#c0392b', '#1abc9c', '#8e7dbe']
  .map((c) => new THREE.Color(c));
export const groupColour = (g) => GROUP_COLOURS[g % GROUP_COLOURS.length];
export const cssColour = (c) => '#' + c.getHexString();

// Selection codes (doc/studio.md, "state"): 0 outside the ROI, 1 in the ROI, 2 + g control of group g.
export const CODE_OUTSIDE = 0, CODE_ROI = 1, CODE_CONTROL0 = 2;
