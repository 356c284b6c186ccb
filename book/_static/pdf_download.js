// Adds "PDF edition" to the theme's download menu, but only when the book's PDF is really next
// to the HTML (_build/html/cabletract.pdf, copied there by `make pdf`). Sphinx writes the path
// to the output root in <html data-content_root>, so the link works from every page.
//
// Whether the PDF is there is found out without a request the browser may refuse:
// * `make pdf` writes, beside the PDF, the marker script cabletract-pdf.js, which sets
//   window.cabletractPdf to the PDF's file name. This page loads the marker with a <script>
//   element, which works from file:// (where fetch and XMLHttpRequest are blocked) as well as
//   from a server; if the marker is missing, the script fails to load and no entry appears.
// * Served over http(s), the PDF itself is also asked for with a HEAD request, so that a
//   marker left behind by a deleted PDF does not show a dead link.
(function () {
  "use strict";
  var MARKER = "cabletract-pdf.js";

  function addEntry(root, file) {
    var menus = document.querySelectorAll(".dropdown-download-buttons ul");
    menus.forEach(function (menu) {
      if (menu.querySelector(".cabletract-pdf")) {
        return;
      }
      var item = document.createElement("li");
      var link = document.createElement("a");
      link.href = root + file;
      link.className = "btn btn-sm dropdown-item cabletract-pdf";
      link.title = "Download the PDF edition of the book";
      link.setAttribute("data-bs-placement", "left");
      link.innerHTML =
        '<span class="btn__icon-container"><i class="fas fa-file-pdf"></i></span>' +
        '<span class="btn__text-container">PDF edition</span>';
      item.appendChild(link);
      menu.insertBefore(item, menu.firstChild);
    });
  }

  function whenPdfExists(root, file, then) {
    var protocol = window.location.protocol;
    if ((protocol === "http:" || protocol === "https:") && window.fetch) {
      window
        .fetch(root + file, { method: "HEAD", cache: "no-store" })
        .then(function (response) {
          if (response.ok) {
            then();
          }
        })
        .catch(function () {});
    } else {
      then();
    }
  }

  function start() {
    var root = document.documentElement.dataset.content_root || "";
    var marker = document.createElement("script");
    marker.src = root + MARKER;
    marker.onload = function () {
      var file = window.cabletractPdf;
      if (typeof file === "string" && /^[\w.-]+\.pdf$/.test(file)) {
        whenPdfExists(root, file, function () {
          addEntry(root, file);
        });
      }
    };
    marker.onerror = function () {}; // no marker: no PDF was built, no entry
    document.head.appendChild(marker);
  }

  if (document.readyState === "loading") {
    document.addEventListener("DOMContentLoaded", start);
  } else {
    start();
  }
})();
