/** Reading back what a plot drew: the vertices of an SVG path of M/L commands (absolute coordinates). */
export function pathPoints(d: string): [number, number][] {
  const out: [number, number][] = [];
  const re = /[ML]\s*(-?[\d.]+(?:e-?\d+)?)[ ,](-?[\d.]+(?:e-?\d+)?)/gi;
  for (let m = re.exec(d); m; m = re.exec(d)) out.push([Number(m[1]), Number(m[2])]);
  return out;
}
