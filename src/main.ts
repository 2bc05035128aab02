import './ui/styles.css';
import { startApp } from './ui/app';
import { startOfflineSupport } from './ui/offline';

const root = document.getElementById('app')!;
startApp(root);
startOfflineSupport(document.body);

// Inside an LMS (the SCORM package runs in its frame): report results to its gradebook. Top-level
// visits never download the LMS code.
if (window.parent !== window || window.opener) {
  void import('./lms').then((lms) => lms.startLmsReporting());
}
