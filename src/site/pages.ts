/**
 * Pages of the site that are neither the index nor a lesson, generated like the lessons
 * (src/site/plugin.ts serves them in dev and names them as build entries), so the repository's
 * top level keeps only index.html. Each page is a path at the site root and a function that
 * returns its HTML; the page's own script does the rest.
 */
import { renderEmbedPage } from './embed-template.ts';
import { renderPlaygroundPage } from './playground-template.ts';
import { renderReferencePageFromSource } from './reference-template.ts';

export interface SitePage {
  /** Path from the site root, e.g. 'embed.html'. */
  readonly path: string;
  /** The page's HTML (its scripts are Vite entries, as in a lesson page). */
  readonly render: () => string;
}

export const SITE_PAGES: readonly SitePage[] = [
  { path: 'embed.html', render: renderEmbedPage },
  // Every widget's attributes, properties, events and read-out, from the schemas and the manifest's analysis.
  { path: 'reference.html', render: () => renderReferencePageFromSource() },
  // The shader playground: a free one and the exercises (?exercise=<id>).
  { path: 'playground.html', render: renderPlaygroundPage },
];
