/** Entry of every lesson page: page chrome and KaTeX styles, the widgets it has (loaded on demand), equation links. */
import './projector';
import 'katex/dist/katex.min.css';
import './page.css';
import './print.css';
import './offline';
import { defineWidgetsOnDemand } from '../widgets/on-demand';
import { installTermLinks } from './terms';
import { installPageLinks } from './page-links';

installTermLinks();
// Lessons sit one folder below the site's index. A link's state is applied once the page's widgets are defined.
void defineWidgetsOnDemand().then(() => installPageLinks(new URL('..', location.href)));
