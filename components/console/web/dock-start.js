// dock-console's start (index.html): Open MCT with the plugins the console uses, then the
// project's plugin, which builds the objects from the console's dictionary and opens the default
// display. A file of its own, not an inline script: the console's Content-Security-Policy
// (script-src 'self', console_http.c) runs this origin's files only. docs/console.md.
openmct.setAssetPath('openmct');
openmct.install(openmct.plugins.LocalStorage());
openmct.install(openmct.plugins.UTCTimeSystem());
openmct.install(openmct.plugins.Espresso());
openmct.install(openmct.plugins.DisplayLayout());
openmct.install(openmct.plugins.LADTable());
DockConsole.install(openmct).then(() => openmct.start(document.getElementById('app')));
