import './ui/styles.css';
import { startApp } from './app/shell';
import { startOfflineSupport } from './app/offline';

const root = document.getElementById('app')!;
startApp(root);
startOfflineSupport(document.body);

// Inside an LMS (the SCORM package runs in its frame): report results to its gradebook. Top-level
// visits never download the LMS code.
if (window.parent !== window || window.opener) {
  void import('./lms').then((lms) => lms.startLmsReporting());
}
