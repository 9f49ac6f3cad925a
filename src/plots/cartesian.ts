/**
 * Geometry of the x-y plots of <pbr-energy> as data (path strings, tick positions and labels):
 * d3-scale for scales and ticks, d3-shape for lines and areas. No DOM.
 */
import { scaleLinear, type ScaleLinear } from 'd3-scale';
import { area, line } from 'd3-shape';

export interface PlotFrame {
  width: number;
  height: number;
  margin: { top: number; right: number; bottom: number; left: number };
}

export const ENERGY_FRAME: PlotFrame = { width: 400, height: 272, margin: { top: 14, right: 16, bottom: 44, left: 50 } };

export interface AxisTick {
  value: number;
  pos: number;
  label: string;
}

export interface XYScales {
  x: ScaleLinear<number, number>;
  y: ScaleLinear<number, number>;
  xTicks: AxisTick[];
  yTicks: AxisTick[];
}

function ticksOf(scale: ScaleLinear<number, number>, count: number): AxisTick[] {
  const format = scale.tickFormat(count);
  return scale.ticks(count).map((value) => ({ value, pos: scale(value), label: format(value) }));
}

/** Linear x and y scales over the frame's inner rectangle, with d3 ticks (about `count` each). */
export function xyScales(frame: PlotFrame, xDomain: [number, number], yDomain: [number, number], count = 5): XYScales {
  const { width, height, margin } = frame;
  const x = scaleLinear()
    .domain(xDomain)
    .range([margin.left, width - margin.right]);
  const y = scaleLinear()
    .domain(yDomain)
    .range([height - margin.bottom, margin.top]);
  return { x, y, xTicks: ticksOf(x, count), yTicks: ticksOf(y, count) };
}

export interface XY {
  x: number;
  y: number;
}

export function linePath(points: readonly XY[], s: XYScales): string {
  return (
    line<XY>()
      .x((p) => s.x(p.x))
      .y((p) => s.y(p.y))(points as XY[]) ?? ''
  );
}

/** The band between a curve and the constant `top` (the lost energy 1 - E when top = 1). */
export function bandPath(points: readonly XY[], top: number, s: XYScales): string {
  return (
    area<XY>()
      .x((p) => s.x(p.x))
      .y0(() => s.y(top))
      .y1((p) => s.y(p.y))(points as XY[]) ?? ''
  );
}
