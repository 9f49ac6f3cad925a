/** Entry of every lesson page: page chrome and KaTeX styles, the widgets, equation links. */
import './projector';
import 'katex/dist/katex.min.css';
import './page.css';
import './print.css';
import './offline';
import '../widgets/index';
import { installTermLinks } from './terms';
import { installPageLinks } from './page-links';

installTermLinks();
// Lessons sit one folder below the site's index.
installPageLinks(new URL('..', location.href));
